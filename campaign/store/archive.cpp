#include "campaign/store/archive.h"

#include <set>

#include "analysis/seed_aggregate.h"
#include "campaign/store/atomic_file.h"

namespace ss {

Archive::Archive(std::string path, const RunStore& store, const SweepDef& sweep)
    : path_(std::move(path)), store_(store), sweep_(sweep) {}

bool Archive::MatchesStore() const {
  if (!h5::IsReadableHdf5(path_)) return false;
  try {
    h5::File file = h5::File::OpenReadOnly(path_);
    h5::Group root = file.Root();
    if (!root.Has("campaign") || !root.Has("runs")) return false;
    if (root.OpenGroup("campaign").GetAttrString("sweep_hash") != sweep_.hash) return false;
    h5::Group runs = root.OpenGroup("runs");
    std::set<std::string> in_archive;
    for (const std::string& id : runs.Children()) in_archive.insert(id);
    std::set<std::string> in_store;
    for (const auto& [id, status] : store_.StoredRuns()) {
      in_store.insert(id);
      if (!in_archive.count(id)) return false;
      h5::Group run = runs.OpenGroup(id);
      if (!run.HasAttr("status") || run.GetAttrString("status") != status || !run.Has("analysis"))
        return false;
    }
    return in_archive == in_store;
  } catch (const std::exception&) {
    return false;
  }
}

void Archive::RememberStatistics(const std::string& job_id, const h5::Group& run) {
  status_[job_id] = run.GetAttrString("status");
  stats_[job_id] = AnalyzeSeries(run, sweep_.analysis);
}

std::string Archive::Synchronize() {
  if (!MatchesStore()) {
    Rebuild();
    return "archive missing or out of step with the run files: rebuilt from " +
           std::to_string(stats_.size()) + " stored runs";
  }
  stats_.clear();
  status_.clear();
  h5::File file = h5::File::OpenReadOnly(path_);
  const h5::Group runs = file.Root().OpenGroup("runs");
  for (const std::string& id : runs.Children()) RememberStatistics(id, runs.OpenGroup(id));
  return "archive checked (" + std::to_string(stats_.size()) + " stored runs)";
}

void Archive::Rebuild() {
  const std::string temporary = TemporaryPathFor(path_);
  {
    h5::File file = h5::File::Create(temporary);
    h5::Group root = file.Root();
    WriteRootAttributes(root);
    h5::Group runs = root.CreateGroup("runs");
    stats_.clear();
    status_.clear();
    for (const auto& [id, status] : store_.StoredRuns()) {
      h5::File run_file = h5::File::OpenReadOnly(store_.PathOf(id));
      h5::Group source = run_file.Root().OpenGroup("runs");
      runs.CopyFrom(source, id);
      RememberStatistics(id, runs.OpenGroup(id));
    }
    WriteCampaignGroup(root);
    file.Close();
  }
  CommitFile(temporary, path_);
}

void Archive::Add(const std::string& job_id) {
  h5::File file = h5::File::OpenReadWrite(path_);
  h5::Group root = file.Root();
  h5::Group runs = root.OpenGroup("runs");
  if (runs.Has(job_id)) runs.Remove(job_id);
  {
    h5::File run_file = h5::File::OpenReadOnly(store_.PathOf(job_id));
    runs.CopyFrom(run_file.Root().OpenGroup("runs"), job_id);
  }
  RememberStatistics(job_id, runs.OpenGroup(job_id));
  root.Remove("campaign");
  WriteCampaignGroup(root);
  file.Close();
}

std::size_t ImportArchive(const std::string& archive_path, const RunStore& store) {
  h5::File file = h5::File::OpenReadOnly(archive_path);
  const h5::Group root = file.Root();
  store.CreateDirectory();
  std::size_t imported = 0;
  const h5::Group runs = root.OpenGroup("runs");
  for (const std::string& id : runs.Children()) {
    const std::string path = store.PathOf(id);
    const std::string temporary = TemporaryPathFor(path);
    {
      h5::File run_file = h5::File::Create(temporary);
      h5::Group run_root = run_file.Root();
      WriteRootAttributes(run_root);
      run_root.CreateGroup("runs").CopyFrom(runs, id);
      run_file.Close();
    }
    CommitFile(temporary, path);
    ++imported;
  }
  store.WriteSweepText(root.OpenGroup("campaign").GetAttrString("sweep_json"));
  return imported;
}

namespace {

// A parameter point is everything about a job but its seed.
std::string PointKey(const JobDef& job) {
  nlohmann::json j = CanonicalJson(job);
  j.erase("seed");
  return j.dump();
}

struct Column {
  std::string name, unit;
  std::vector<double> values;
};

}  // namespace

void Archive::WriteCampaignGroup(h5::Group& root) const {
  h5::Group campaign = root.CreateGroup("campaign");
  campaign.SetAttr("name", sweep_.name);
  campaign.SetAttr("sweep_json", sweep_.canonical_text);
  campaign.SetAttr("sweep_hash", sweep_.hash);
  campaign.SetAttr("n_jobs", static_cast<std::int64_t>(sweep_.jobs.size()));

  // One row per parameter point with at least one finished run, in sweep order.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const JobDef*>> jobs_of;
  for (const JobDef& job : sweep_.jobs) {
    const std::string key = PointKey(job);
    if (!jobs_of.count(key)) order.push_back(key);
    jobs_of[key].push_back(&job);
  }
  std::vector<Column> cols = {
      {"phi", "1", {}}, {"mu_d_pb", "1", {}}, {"mu_s_pb", "1", {}}, {"dt", "sqrt(d/g)", {}},
      {"velocity_iterations", "1", {}}, {"position_iterations", "1", {}}, {"steps", "step", {}},
      {"n_seeds", "1", {}}, {"n_done", "1", {}}, {"n_unstable", "1", {}}, {"n_failed", "1", {}},
      {"mean_force", "m g", {}}, {"mean_force_se", "m g", {}}, {"force_p10", "m g", {}},
      {"force_p90", "m g", {}}, {"creep_velocity", "rad/sqrt(d/g)", {}},
      {"creep_velocity_se", "rad/sqrt(d/g)", {}}, {"waiting_time", "sqrt(d/g)", {}},
      {"waiting_time_se", "sqrt(d/g)", {}}, {"stuck_fraction", "1", {}}, {"stuck_fraction_se", "1", {}},
      {"total_sticks", "1", {}}, {"few_stick_runs", "1", {}}};
  for (const std::string& key : order) {
    std::vector<RunStatistics> done;
    int unstable = 0, failed = 0;
    for (const JobDef* job : jobs_of[key]) {
      const std::string id = JobId(*job);
      auto status = status_.find(id);
      if (status == status_.end()) continue;
      if (status->second == "done") done.push_back(stats_.at(id));
      else if (status->second == "unstable") ++unstable;
      else ++failed;
    }
    if (done.empty() && unstable + failed == 0) continue;
    const JobDef& job = *jobs_of[key].front();
    const PointAggregate a = AggregateSeeds(done);
    const double row[] = {job.phi, job.mu_d_pb, job.mu_s_pb, job.method.dt,
                          double(job.method.velocity_iterations), double(job.method.position_iterations),
                          double(job.steps), double(jobs_of[key].size()), double(done.size()),
                          double(unstable), double(failed), a.mean_force.mean, a.mean_force.se,
                          a.force_p10.mean, a.force_p90.mean, a.creep_velocity.mean, a.creep_velocity.se,
                          a.waiting_time.mean, a.waiting_time.se, a.stuck_fraction.mean,
                          a.stuck_fraction.se, double(a.total_sticks), double(a.few_stick_runs)};
    for (std::size_t c = 0; c < cols.size(); ++c) cols[c].values.push_back(row[c]);
  }
  h5::Group table = campaign.CreateGroup("table");
  for (const Column& c : cols) table.WriteDataset(c.name, c.values, c.unit);
}

}  // namespace ss
