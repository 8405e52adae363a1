// The campaign's single archive, always derived from the run store: checked at every start and
// rebuilt from the run files if it is missing, damaged or disagrees with them. Written by the
// master alone (serial HDF5).
//
// Why the table is not rewritten with every run: HDF5 never gives back the space of a removed
// object, so replacing /campaign/table at each stored run grew the archive by the table's size
// every time (about 4 KB then; the pooled PDFs make it larger). Runs are copied in as they are
// stored; the table is written when the archive is rebuilt, when a campaign session ends or
// stops, at start-up when it does not show the stored runs (after a kill), and with a stored
// run once table_interval_seconds have passed since it was last written, so that readers of a
// running campaign (the figures) see its points at most that late. The archive then grows with
// the session's length (a table per interval), not with the number of runs.
//
// Readers while a campaign runs: HDF5 locks a file for as long as a process holds it open, a
// writer against everyone, a reader against writers. The master holds the archive for writing
// only while it copies one run in (milliseconds); a reader that meets it retries (status, the
// Python readers). A reader that holds the archive for longer (figures drawing, an h5py session)
// would have kept the master out and, before, ended the campaign: now the stored runs wait,
// safe in their run files, and go in with the next run that gets through; at the end of the
// session, if a reader still holds it, the archive is written whole under a new name and
// renamed over the old one, which the reader goes on reading undisturbed.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "analysis/run_statistics.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/run_store.h"

namespace ss {

// Whether the file is a campaign's archive (it has /runs and /campaign with its sweep text), and
// whether it is a slim copy of one (stickslip slim: the runs without their series, for committing;
// a campaign rebuilding it from run files would destroy what it alone may still hold).
bool IsCampaignArchive(const std::string& path);
bool IsSlimCopy(const std::string& path);

// Writes the archived run `job_id` of `runs` (an archive's /runs group) as the store's run file,
// whole or not at all. From a slim copy (`slim_copy` names it), the run is marked kSeriesDropped
// and its content digest is written anew.
void ImportArchivedRun(const h5::Group& runs, const std::string& job_id, const RunStore& store,
                       const std::string& slim_copy = "");

// Recovers into a run store what only the archive holds (copied without its run folder, or with
// part of it): the campaign's sweep text if the store has none, written first, then every
// archived run not in `stored` that is whole and named by its own job id, as its own run file.
// Interrupted, it leaves a store the next call completes. Returns the runs imported.
std::size_t ImportArchive(const std::string& archive_path, const RunStore& store, const std::set<std::string>& stored);

class Archive {
 public:
  // A copy waits up to reader_wait_seconds for a reader to close the archive before its run is
  // left waiting: a reader such as `stickslip status` holds it for a fraction of a second.
  Archive(std::string path, const RunStore& store, const SweepDef& sweep, double reader_wait_seconds = 2.0,
          double table_interval_seconds = 600.0);

  // Makes the archive hold exactly `runs`, the store's (RunStore::StoredRuns, scanned once by
  // the caller), with a table that shows them. Returns what was done, for the log.
  std::string Synchronize(const std::vector<StoredRun>& runs);
  // Copies one newly stored run in, with any still waiting; the table waits for Complete, or
  // is rewritten too once table_interval_seconds have passed (see above).
  // Returns false when a reader holds the archive: the run waits (see above).
  bool Add(const StoredRun& run);
  std::size_t waiting() const { return waiting_.size(); }
  // Copies in the runs still waiting and rewrites /campaign/table unless it shows the runs
  // already. Returns what was done when a reader held the archive, for the log; else "".
  std::string Complete();

 private:
  bool Matches(const std::vector<StoredRun>& runs) const;
  // Reads every archived run's statistics and the table's hash; false if any cannot be read.
  bool RememberArchivedRuns();
  // Opens the archive for writing (waiting up to wait_seconds for readers) and applies `change`.
  // Throws h5::FileLocked, having changed nothing, while a reader holds the archive; any other
  // failure throws StorageError.
  void Update(double wait_seconds, const std::function<void(h5::Group& root)>& change);
  void CopyIn(h5::Group& root, const std::string& job_id);
  void Rebuild(const std::vector<StoredRun>& runs);
  void RememberStatistics(const std::string& job_id, const h5::Group& run);
  std::string RunsHash() const;
  void WriteCampaignGroup(h5::Group& root);
  void WriteTableGroup(h5::Group& campaign);
  void RewriteTable(h5::Group& root);

  std::string path_;
  double reader_wait_seconds_;
  std::chrono::duration<double> table_interval_;
  std::chrono::steady_clock::time_point table_written_ = std::chrono::steady_clock::now();
  const RunStore& store_;
  const SweepDef& sweep_;
  std::map<std::string, RunStatistics> stats_;  // per stored run, for the table
  std::map<std::string, RunStatus> status_;
  std::string table_hash_;          // RunsHash() of the runs the archive's table shows
  std::string last_added_;          // the run copied in last
  std::vector<StoredRun> waiting_;  // stored, not yet in the archive: a reader held it
};

}  // namespace ss
