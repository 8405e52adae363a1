#include "campaign/format/slim_copy.h"

#include <map>
#include <set>
#include <stdexcept>

#include "analysis/stick_rise.h"
#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/format_version.h"
#include "campaign/format/point_table.h"
#include "campaign/format/run_file.h"
#include "campaign/format/stored_analysis.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/run_outcome.h"
#include "campaign/spec/sweep.h"

namespace ss {

namespace {

// The run groups a slim copy leaves out.
const std::set<std::string> kDropped = {"series", "snapshots"};

// A running campaign's master holds its archive for writing while it copies a run in.
constexpr double kWaitForTheMasterSeconds = 30.0;

// The run's stick rises as kStickRise rows, or false when it has no series to measure them from.
// Only the sticks' times select the samples a rise is measured over.
bool WriteStickRises(const h5::Group& run, h5::Group& target) {
  if (!run.Has("series/time") || !run.Has("series/spring_force") || !run.Has("analysis/sticks")) return false;
  const std::vector<StickRise> rises =
      StickRises(run.ReadDoubles("series/time"), run.ReadDoubles("series/spring_force"),
                 ReadSticks(run.OpenGroup("analysis")), StuckForceRate(JobFromJsonText(run.GetAttrString("job_json"))));
  std::vector<double> rows;
  for (const StickRise& rise : rises) {
    rows.push_back(rise.ratio);
    rows.push_back(rise.r2);
  }
  target.WriteDataset(kStickRise, rows, "1", {rises.size(), 2});
  target.SetDatasetAttr(kStickRise, "columns", "slope / (K omega / r), R^2: per stick, from the series");
  return true;
}

void WriteSlimRuns(const h5::Group& source, h5::Group& root) {
  h5::Group runs = root.CreateGroup("runs");
  if (!source.Has("runs")) return;
  const h5::Group source_runs = source.OpenGroup("runs");
  for (const std::string& job_id : source_runs.Children()) {
    const h5::Group run = source_runs.OpenGroup(job_id);
    h5::Group target = runs.CreateGroup(job_id);
    target.CopyAttributesFrom(run);
    for (const std::string& name : run.Children())
      if (!kDropped.count(name)) target.CopyFrom(run, name);
    // A run analysed since the rises are stored has them in its analysis (copied above); one
    // reused from a slim copy has them as kStickRise (copied above), or neither them nor series
    // (from a copy older than the rises). Only a run analysed before gets them from its series.
    if (!run.Has(kStickRise) && !run.Has("analysis/stick_rise_ratio")) WriteStickRises(run, target);
  }
}

// The archive's campaign group but its table, which is built again from the copy's runs (their
// stored analysis, StatisticsForTable) as a campaign reusing them builds its table: a copy made
// of a copy gets the columns of the code that makes it, not those of the archive's first table.
void WriteSlimCampaign(const h5::Group& source, const std::string& archive_path, h5::Group& root) {
  const h5::Group from = source.OpenGroup("campaign");
  if (!from.HasAttr("sweep_json")) throw std::runtime_error(archive_path + ": its /campaign has no sweep_json");
  h5::Group campaign = root.CreateGroup("campaign");
  campaign.CopyAttributesFrom(from);
  for (const std::string& name : from.Children())
    if (name != "table") campaign.CopyFrom(from, name);
  const SweepDef sweep = ParseSweepText(from.GetAttrString("sweep_json"));
  std::map<std::string, RunStatus> status;
  std::map<std::string, RunStatistics> stats;
  const h5::Group runs = root.OpenGroup("runs");
  for (const std::string& id : runs.Children()) {
    const h5::Group run = runs.OpenGroup(id);
    status[id] = ParseRunStatus(run.GetAttrString("status")).value_or(RunStatus::kFailed);
    stats[id] = StatisticsForTable(run, sweep.analysis);
  }
  WritePointTable(campaign, sweep, status, stats);
}

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The file opened read-only once a running campaign's master lets go of it, then checked whole
// (in the checker process: HDF5 may crash on a damaged file) while held, so that the master
// cannot write meanwhile, and its format checked.
h5::File OpenWhole(const std::string& path) {
  if (!FileExists(path)) throw std::runtime_error("cannot open " + path + ": no such file");
  h5::File file = h5::File::OpenReadOnly(path, kWaitForTheMasterSeconds);
  if (!h5::IsReadableHdf5(path)) throw std::runtime_error(path + " is damaged: HDF5 cannot read it whole");
  RequireKnownFormat(file.Root(), path);
  return file;
}

}  // namespace

void WriteSlimCopy(const std::string& archive_path, const std::string& slim_path) {
  h5::File archive = OpenWhole(archive_path);
  const h5::Group source = archive.Root();
  if (!source.Has("campaign")) throw std::runtime_error(archive_path + " is not a campaign archive (no /campaign)");
  const std::string temporary = TemporaryPathFor(slim_path);
  WriteOrRemove(slim_path, temporary, [&] {
    h5::File copy = h5::File::Create(temporary);
    h5::Group root = copy.Root();
    root.CopyAttributesFrom(source);
    root.SetAttr(kSlimOf, BaseName(archive_path));
    root.SetAttr(kSlimDropped, "series, snapshots");
    for (const std::string& name : source.Children())
      if (name != "runs" && name != "campaign") root.CopyFrom(source, name);
    WriteSlimRuns(source, root);
    WriteSlimCampaign(source, archive_path, root);
    copy.Close();
    CommitFile(temporary, slim_path);
  });
}

bool HoldsEveryJobDone(const std::string& path, const std::vector<std::string>& job_ids) {
  h5::File file = OpenWhole(path);
  const h5::Group root = file.Root();
  if (!root.Has("campaign")) return false;
  const std::vector<std::string> planned = job_ids.empty() ? root.ReadStrings("campaign/jobs/job_id") : job_ids;
  for (const std::string& id : planned) {
    const std::string run = "runs/" + id;
    if (!root.Has(run) || ParseRunStatus(root.OpenGroup(run).GetAttrString("status")) != RunStatus::kDone) return false;
  }
  return true;
}

}  // namespace ss
