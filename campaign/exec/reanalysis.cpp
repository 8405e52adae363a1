#include "campaign/exec/reanalysis.h"

#include <sstream>
#include <stdexcept>

#include "analysis/camera_frames.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/format/format_version.h"
#include "campaign/format/point_table.h"
#include "campaign/format/run_file.h"
#include "campaign/format/stored_analysis.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/analysis_json.h"
#include "campaign/spec/run_outcome.h"
#include "campaign/spec/sweep.h"

namespace ss {

StoredFile KindOfStoredFile(const std::string& path) {
  // HDF5 itself can stall or crash on a damaged file: the checker process reads it whole first.
  if (!h5::IsReadableHdf5(path)) throw std::runtime_error(path + " is damaged: HDF5 cannot read it whole");
  h5::File file = h5::File::OpenReadOnly(path);
  const h5::Group root = file.Root();
  if (!root.Has("runs")) return StoredFile::kNoRuns;  // said so: no stickslip file, whatever its version
  RequireKnownFormat(root, path);
  return root.Has("campaign") ? StoredFile::kArchive : StoredFile::kRunFile;
}

namespace {

// 0.1 rather than the 0.10000000000000003 of a recorded time's rounding.
std::string Rounded(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// Camera frames must span a recorded interval of every run (AnalyzeRun would refuse the first run
// that has a longer one): said here, before any run is analysed.
void CheckFramesFitRuns(const std::string& path, const h5::Group& root, const AnalysisDef& def) {
  if (!(def.velocity_frame_interval > 0.0) || !root.Has("runs")) return;  // a checkpoint: AnalyzeRun checks
  const h5::Group runs = root.OpenGroup("runs");
  for (const std::string& id : runs.Children()) {
    const h5::Group run = runs.OpenGroup(id);
    if (!run.Has("series")) continue;  // refused on its own (RunsWithoutSeries)
    const double recorded = LongestRecordedInterval(run.OpenGroup("series").ReadDoubles("time"));
    if (!FramesSpanRecordedInterval(def.velocity_frame_interval, recorded))
      throw std::runtime_error(path + ": analysis.velocity_frame_interval: " + Rounded(def.velocity_frame_interval) +
                               " is shorter than run " + id + "'s recorded interval, " + Rounded(recorded) +
                               "; a frame must span at least one recorded interval");
  }
}

}  // namespace

AnalysisDef ReanalysisSettings(const std::string& path, const AnalysisChanges& changes) {
  h5::File file = h5::File::OpenReadOnly(path);
  const h5::Group root = file.Root();
  // A checkpoint or a kept state carries checkpoint_format instead, checked where it is read.
  if (!IsCheckpoint(root)) RequireKnownFormat(root, path);
  const std::string sweep_text = root.Has("campaign") ? root.OpenGroup("campaign").GetAttrString("sweep_json") : "";
  std::vector<std::string> problems;
  const AnalysisDef def = AnalysisWithChanges(sweep_text, changes, problems);
  if (!problems.empty()) throw std::runtime_error(path + ": " + problems.front());
  ValidateAnalysisDef(def);
  CheckFramesFitRuns(path, root, def);
  return def;
}

std::vector<std::string> RunsWithoutSeries(const std::string& path) {
  h5::File file = OpenFormatFile(path);
  const h5::Group runs = file.Root().OpenGroup("runs");
  std::vector<std::string> ids;
  for (const std::string& id : runs.Children())
    if (!runs.OpenGroup(id).Has("series")) ids.push_back(id);
  return ids;
}

std::map<std::string, RunStatistics> ReanalyzeFile(const std::string& path, const AnalysisDef& def) {
  h5::File file = h5::File::OpenReadWrite(path);
  h5::Group root = file.Root();
  RequireKnownFormat(root, path);
  std::map<std::string, RunStatistics> stats;
  std::map<std::string, RunStatus> status;
  h5::Group runs = root.OpenGroup("runs");
  for (const std::string& id : runs.Children()) {
    h5::Group run = runs.OpenGroup(id);
    stats[id] = AnalyzeStoredRun(run, def);
    status[id] = ParseRunStatus(run.GetAttrString("status")).value_or(RunStatus::kFailed);
  }
  if (root.Has("campaign")) {
    h5::Group campaign = root.OpenGroup("campaign");
    const SweepDef sweep = SweepWithAnalysis(campaign.GetAttrString("sweep_json"), def);
    campaign.SetAttr("sweep_json", sweep.canonical_text);
    campaign.SetAttr("sweep_hash", sweep.hash);
    WritePointTable(campaign, sweep, status, stats);
  }
  file.Close();
  return stats;
}

}  // namespace ss
