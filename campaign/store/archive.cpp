#include "campaign/store/archive.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/point_table.h"
#include "campaign/format/run_file.h"
#include "campaign/format/stored_analysis.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/parameter_point.h"
#include "campaign/spec/run_outcome.h"

namespace ss {

Archive::Archive(std::string path, const RunStore& store, const SweepDef& sweep, double reader_wait_seconds,
                 double table_interval_seconds)
    : path_(std::move(path)),
      reader_wait_seconds_(reader_wait_seconds),
      table_interval_(table_interval_seconds),
      store_(store),
      sweep_(sweep) {}

bool Archive::Matches(const std::vector<StoredRun>& stored) const {
  if (!h5::IsReadableHdf5(path_)) return false;
  try {
    h5::File file = h5::File::OpenReadOnly(path_);
    h5::Group root = file.Root();
    RequireKnownFormat(root, path_);
    if (!root.Has("campaign/jobs") || !root.Has("runs")) return false;  // no jobs: an older layout
    if (root.Has("constants") && !ContentDigestMatches(root.OpenGroup("constants"))) return false;
    const h5::Group campaign = root.OpenGroup("campaign");
    if (campaign.GetAttrString("sweep_hash") != sweep_.hash || !ContentDigestMatches(campaign)) return false;
    h5::Group runs = root.OpenGroup("runs");
    std::set<std::string> in_archive;
    for (const std::string& id : runs.Children()) in_archive.insert(id);
    std::set<std::string> in_store;
    for (const StoredRun& s : stored) {
      in_store.insert(s.job_id);
      if (!in_archive.count(s.job_id)) return false;
      h5::Group run = runs.OpenGroup(s.job_id);
      if (!run.HasAttr("status") || run.GetAttrString("status") != ToString(s.status) || !run.Has("analysis") ||
          !ContentDigestMatches(run))
        return false;
    }
    return in_archive == in_store;
  } catch (const UnknownFormat&) {
    throw;  // refused, not rebuilt over
  } catch (const std::exception&) {
    return false;
  }
}

void Archive::RememberStatistics(const std::string& job_id, const h5::Group& run) {
  status_[job_id] = ParseRunStatus(run.GetAttrString("status")).value_or(RunStatus::kFailed);
  stats_[job_id] = StatisticsForTable(run, sweep_.analysis);
}

std::string Archive::RunsHash() const { return PointTableRunsHash(status_); }

bool Archive::RememberArchivedRuns() {
  stats_.clear();
  status_.clear();
  table_hash_.clear();
  try {
    h5::File file = h5::File::OpenReadOnly(path_);
    const h5::Group root = file.Root();
    const h5::Group runs_group = root.OpenGroup("runs");
    for (const std::string& id : runs_group.Children()) RememberStatistics(id, runs_group.OpenGroup(id));
    if (root.Has("campaign/table") && root.OpenGroup("campaign/table").HasAttr("runs_hash"))
      table_hash_ = root.OpenGroup("campaign/table").GetAttrString("runs_hash");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::string Archive::Synchronize(const std::vector<StoredRun>& runs) {
  // An archive whose runs cannot be analysed (a series of the wrong type, say) is as damaged as
  // an unreadable one: it was a campaign's exit 1, and is now rebuilt too.
  if (!Matches(runs) || !RememberArchivedRuns()) {
    Rebuild(runs);
    return "archive missing, damaged or out of step with the run files: rebuilt from " + std::to_string(stats_.size()) +
           " stored runs";
  }
  const bool stale = table_hash_ != RunsHash();
  const std::string note = Complete();
  return "archive checked (" + std::to_string(stats_.size()) + " stored runs)" + (stale ? ", table rewritten" : "") +
         (note.empty() ? "" : "; " + note);
}

namespace {

// A run stored before runs carried their point id and reason code gets them on its way into the
// archive, from what it does carry, so readers of the archive need no second path for it.
void AddWhatOlderRunsLack(h5::Group run) {
  if (!run.HasAttr("point_id")) run.SetAttr("point_id", PointId(JobFromJsonText(run.GetAttrString("job_json"))));
  if (!run.HasAttr("reason_code")) {
    const auto status = ParseRunStatus(run.GetAttrString("status"));
    run.SetAttr("reason_code", status ? LegacyReasonCode(*status) : "unstable");
  }
}

}  // namespace

void Archive::Rebuild(const std::vector<StoredRun>& stored) {
  const std::string temporary = TemporaryPathFor(path_);
  WriteOrRemove(path_, temporary, [&] {
    h5::File file = h5::File::Create(temporary);
    h5::Group root = file.Root();
    WriteFileHeader(root);
    h5::Group runs = root.CreateGroup("runs");
    stats_.clear();
    status_.clear();
    for (const StoredRun& s : stored) {
      h5::File run_file = h5::File::OpenReadOnly(store_.PathOf(s.job_id));
      h5::Group source = run_file.Root().OpenGroup("runs");
      runs.CopyFrom(source, s.job_id);
      AddWhatOlderRunsLack(runs.OpenGroup(s.job_id));
      RememberStatistics(s.job_id, runs.OpenGroup(s.job_id));
    }
    WriteCampaignGroup(root);
    file.Close();
    CommitFile(temporary, path_);
  });
}

void Archive::CopyIn(h5::Group& root, const std::string& job_id) {
  // HDF5 keeps variable-length strings in global heap collections of 4 KiB or more, and starts
  // a new one in every session that writes a string unless one with room is already loaded.
  // Reading the string written last loads the newest collection, so this run's strings fill it:
  // without this, every stored run grew the archive by about 4 KB beyond its own size.
  if (!last_added_.empty() && root.Has("runs/" + last_added_))
    root.OpenGroup("runs/" + last_added_).GetAttrString("job_json");
  else if (root.Has("campaign/table"))
    root.OpenGroup("campaign/table").GetAttrString("runs_hash");
  h5::Group runs = root.OpenGroup("runs");
  if (runs.Has(job_id)) runs.Remove(job_id);
  {
    h5::File run_file = h5::File::OpenReadOnly(store_.PathOf(job_id));
    runs.CopyFrom(run_file.Root().OpenGroup("runs"), job_id);
  }
  AddWhatOlderRunsLack(runs.OpenGroup(job_id));
  RememberStatistics(job_id, runs.OpenGroup(job_id));
  last_added_ = job_id;
}

bool Archive::Add(const StoredRun& run) {
  // Once a reader is known to hold the archive, the master does not stop to wait for it again.
  const double wait = waiting_.empty() ? reader_wait_seconds_ : 0.0;
  const bool table_due = std::chrono::steady_clock::now() - table_written_ >= table_interval_;
  waiting_.push_back(run);
  try {
    Update(wait, [&](h5::Group& root) {
      for (const StoredRun& r : waiting_) CopyIn(root, r.job_id);
      if (table_due) RewriteTable(root);
    });
  } catch (const h5::FileLocked&) {
    return false;
  }
  waiting_.clear();
  return true;
}

std::string Archive::Complete() {
  if (waiting_.empty() && table_hash_ == RunsHash()) return "";
  try {
    Update(reader_wait_seconds_, [&](h5::Group& root) {
      for (const StoredRun& r : waiting_) CopyIn(root, r.job_id);
      if (table_hash_ != RunsHash()) RewriteTable(root);
    });
    waiting_.clear();
    return "";
  } catch (const h5::FileLocked&) {
    std::vector<StoredRun> runs = waiting_;
    for (const auto& [id, status] : status_) runs.push_back({id, status});
    std::sort(runs.begin(), runs.end(), [](const StoredRun& a, const StoredRun& b) { return a.job_id < b.job_id; });
    Rebuild(runs);
    waiting_.clear();
    return "a reader held the archive open: written whole under a new name, the reader keeps the old file";
  }
}

void Archive::Update(double wait_seconds, const std::function<void(h5::Group& root)>& change) {
  // Written in place, so a failure cannot be undone here: a half-written archive is found and
  // rebuilt from the run files at the next start (Matches).
  try {
    h5::File file = h5::File::OpenReadWrite(path_, wait_seconds);
    h5::Group root = file.Root();
    change(root);
    file.Close();
  } catch (const h5::FileLocked&) {
    throw;
  } catch (const std::exception& e) {
    throw StorageError(path_, StorageProblem(DirectoryOf(path_), e.what()));
  }
}

bool IsCampaignArchive(const std::string& path) {
  if (!h5::IsReadableHdf5(path)) return false;
  try {
    h5::File file = h5::File::OpenReadOnly(path);
    const h5::Group root = file.Root();
    return root.Has("runs") && root.Has("campaign") && root.OpenGroup("campaign").HasAttr("sweep_json");
  } catch (const std::exception&) {
    return false;
  }
}

bool IsSlimCopy(const std::string& path) {
  if (!h5::IsReadableHdf5(path)) return false;
  try {
    return h5::File::OpenReadOnly(path).Root().HasAttr("slim_of");
  } catch (const std::exception&) {
    return false;
  }
}

void ImportArchivedRun(const h5::Group& runs, const std::string& job_id, const RunStore& store,
                       const std::string& slim_copy) {
  const std::string path = store.PathOf(job_id);
  const std::string temporary = TemporaryPathFor(path);
  WriteOrRemove(path, temporary, [&] {
    h5::File run_file = h5::File::Create(temporary);
    h5::Group run_root = run_file.Root();
    WriteFileHeader(run_root);
    run_root.CreateGroup("runs").CopyFrom(runs, job_id);
    if (!slim_copy.empty()) {
      // The slim copy kept the digest of the run with its series, which no longer matches.
      h5::Group run = run_root.OpenGroup("runs/" + job_id);
      run.SetAttr(kSeriesDropped, slim_copy);
      WriteContentDigest(run);
    }
    run_file.Close();
    CommitFile(temporary, path);
  });
}

std::size_t ImportArchive(const std::string& archive_path, const RunStore& store, const std::set<std::string>& stored) {
  h5::File file = OpenFormatFile(archive_path);
  const h5::Group root = file.Root();
  store.CreateDirectory();
  // The sweep text first: run files without it would make the next start refuse to guess.
  if (!store.ReadSweepText()) store.WriteSweepText(root.OpenGroup("campaign").GetAttrString("sweep_json"));
  const h5::Group runs = root.OpenGroup("runs");
  std::size_t imported = 0;
  for (const std::string& id : runs.Children()) {
    if (stored.count(id)) continue;
    // A group's name is outside its content digest: a damaged name must not become a run file.
    const h5::Group run = runs.OpenGroup(id);
    if (!RunGroupIsWhole(run) || !run.HasAttr("job_id") || run.GetAttrString("job_id") != id) continue;
    ImportArchivedRun(runs, id, store);
    ++imported;
  }
  return imported;
}

void Archive::WriteCampaignGroup(h5::Group& root) {
  h5::Group campaign = root.CreateGroup("campaign");
  campaign.SetAttr("name", sweep_.name);
  campaign.SetAttr("sweep_json", sweep_.canonical_text);
  campaign.SetAttr("sweep_hash", sweep_.hash);
  campaign.SetAttr("n_jobs", static_cast<std::int64_t>(sweep_.jobs.size()));
  // The planned jobs, fully resolved, in sweep order: readers take settings from here instead
  // of expanding the sweep again.
  std::vector<std::string> ids, texts, points;
  for (const JobDef& job : sweep_.jobs) {
    ids.push_back(JobId(job));
    texts.push_back(CanonicalJsonText(job));
    points.push_back(PointId(job));
  }
  h5::Group jobs = campaign.CreateGroup("jobs");
  jobs.WriteDataset("job_id", ids, "1");
  jobs.WriteDataset("job_json", texts, "1");
  jobs.WriteDataset("point_id", points, "1");
  WriteTableGroup(campaign);
}

void Archive::RewriteTable(h5::Group& root) {
  h5::Group campaign = root.OpenGroup("campaign");
  WriteTableGroup(campaign);
}

void Archive::WriteTableGroup(h5::Group& campaign) {
  WritePointTable(campaign, sweep_, status_, stats_);
  table_hash_ = RunsHash();
  table_written_ = std::chrono::steady_clock::now();
}

}  // namespace ss
