// One run in the archive layout (README, "Archive layout"): /runs/<job_id> with its parameters,
// status and metadata as attributes, its series, snapshots and analysis. A single-run file and a
// campaign archive write runs through these same functions.
#pragma once

#include <string>

#include "analysis/analysis_settings.h"
#include "analysis/run_statistics.h"
#include "campaign/format/format_version.h"
#include "campaign/h5/h5file.h"
#include "core/job.h"
#include "core/run.h"

namespace ss {

struct RunMeta {
  std::string host;
  int rank = 0;
  std::string start_time, end_time;  // ISO 8601, UTC
  std::string from_state;            // a run continued from a saved state: that state's job and step
  std::string builds;                // the commits that computed it, oldest first (WithThisBuild)
};

// What every run file and archive begins with: root attributes naming the software, its
// version and commit, Box2D, HDF5 and the format; and /constants, the physical constants of the
// model and of the lab units (core/units.h), one scalar dataset each with its unit.
void WriteFileHeader(h5::Group& root);

// Writes /runs/<job_id> (creating /runs if needed). The group must not exist yet.
// Series and snapshots are compressed (shuffle + deflate).
h5::Group WriteRun(h5::Group& root, const JobDef& job, const RunOutput& output, const RunMeta& meta);

// The series/ and snapshots/ groups, shared by run files and checkpoints.
void WriteSeriesGroup(h5::Group& parent, const Series& series);
Series ReadSeriesGroup(const h5::Group& parent);
void WriteSnapshotsGroup(h5::Group& parent, const Snapshots& snapshots);
Snapshots ReadSnapshotsGroup(const h5::Group& parent);

// Replaces the run's analysis/ group with these statistics.
void WriteAnalysis(h5::Group& run, const RunStatistics& stats, const AnalysisDef& def);
// The statistics the run's analysis/ group holds, as WriteAnalysis wrote them; its sticks by time
// only (their sample indices are not stored). For a run without its series.
RunStatistics ReadAnalysis(const h5::Group& run);
// The sticks an analysis/ group holds, by time only (their sample indices are not stored).
std::vector<Stick> ReadSticks(const h5::Group& analysis);

// The attribute of a run that came from a slim copy (stickslip slim, format/slim_copy.h) without its series and
// snapshots: it names the copy. Such a run is done, with its analysis, but cannot be analysed
// again.
constexpr const char* kSeriesDropped = "series_dropped";

// A run's own checksum, its attribute content_digest: the ContentDigest of its group (all but the
// digest itself), written last. Why: HDF5's default file format checksums nothing, so a run file
// whose values or types were changed (a flipped bit, a script writing into it) still read back
// as whole, and it was counted stored and copied into the archive as it was. Checked when run
// files and the archive are read at start-up; a run stored before the digest has none. The
// archive's /campaign group (the planned jobs and the table) carries one the same way.
void WriteContentDigest(h5::Group& group);
bool ContentDigestMatches(const h5::Group& group);  // true also for a group without one

// A whole single-run file, written to a temporary name, fsynced and renamed: whole or absent.
RunStatistics WriteRunFile(const std::string& path, const JobDef& job, const RunOutput& output, const RunMeta& meta,
                           const AnalysisDef& def);

std::string UtcNow();
std::string HostName();

}  // namespace ss
