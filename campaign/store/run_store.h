// The durable record of a campaign: one HDF5 file per finished job in ARCHIVE.runs/, each
// written under a temporary name, fsynced and renamed. A job is done when its file is valid;
// the archive is only ever built from these files, so losing the archive loses nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "campaign/format/run_file.h"
#include "campaign/spec/job_json.h"

namespace ss {

struct StoredRun {
  std::string job_id;
  RunStatus status;
  double wall_seconds = 0.0;  // the run's time on one core, over every session it ran in
};

class RunStore {
 public:
  explicit RunStore(std::string directory);

  const std::string& directory() const { return directory_; }
  std::string PathOf(const std::string& job_id) const;
  std::string CheckpointPathOf(const std::string& job_id) const;
  // A state the job passed through at `step`, kept to go on from (campaign --keep-states).
  std::string StatePathOf(const std::string& job_id, std::int64_t step) const;

  void CreateDirectory() const;
  // The runs with a valid run file, sorted by job id: each file checked whole (in the checker
  // process, h5file.h), then its status read. A campaign scans once at start-up and keeps it.
  std::vector<StoredRun> StoredRuns() const;
  // Jobs with a checkpoint and no run file yet (running, or stopped before they finished), sorted.
  std::vector<std::string> CheckpointedJobs() const;
  // Runs the job's analysis and writes its file atomically. Never leaves a partial file.
  void Write(const JobDef& job, const RunOutput& output, const RunMeta& meta, const AnalysisDef& analysis) const;
  // Removes temporary files left by a process killed while writing (call under the lock).
  void RemoveLeftovers() const;
  // Moves a stored run aside (kept as <id>.h5.retried-N) so the job runs again.
  void SetAside(const std::string& job_id) const;

  // The sweep text the stored runs belong to, kept beside them.
  std::optional<std::string> ReadSweepText() const;
  void WriteSweepText(const std::string& text) const;

 private:
  std::string directory_;
};

// Whether a run group is whole: its status, its series (or the mark of a slim copy's run), its
// analysis, and a content digest that matches.
bool RunGroupIsWhole(const h5::Group& run);

// A valid run file's status and time, or nothing when it is missing, damaged or incomplete.
std::optional<StoredRun> ReadStoredRun(const std::string& path, const std::string& job_id);

}  // namespace ss
