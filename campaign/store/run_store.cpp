#include "campaign/store/run_store.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/format_version.h"
#include "campaign/spec/run_outcome.h"

namespace ss {

RunStore::RunStore(std::string directory) : directory_(std::move(directory)) {}

std::string RunStore::PathOf(const std::string& job_id) const { return directory_ + "/" + job_id + ".h5"; }

std::string RunStore::CheckpointPathOf(const std::string& job_id) const {
  return directory_ + "/" + job_id + ".checkpoint.h5";
}

std::string RunStore::StatePathOf(const std::string& job_id, std::int64_t step) const {
  return directory_ + "/" + job_id + ".state-" + std::to_string(step) + ".h5";
}

void RunStore::CreateDirectory() const {
  if (::mkdir(directory_.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error(directory_ + ": " + std::strerror(errno));
}

bool RunGroupIsWhole(const h5::Group& run) {
  const bool series = run.Has("series") || run.HasAttr(kSeriesDropped);
  return run.HasAttr("status") && series && run.Has("analysis") && ContentDigestMatches(run);
}

std::optional<StoredRun> ReadStoredRun(const std::string& path, const std::string& job_id) {
  std::optional<StoredRun> stored;
  std::string unknown_format;
  const bool readable = h5::IsReadableHdf5(path, [&](const h5::Group& root) {
    try {
      RequireKnownFormat(root, path);
    } catch (const UnknownFormat& e) {
      unknown_format = e.what();  // refused, not taken for damage and run again over it
      return;
    }
    const std::string run_path = "runs/" + job_id;
    if (!root.Has(run_path)) return;
    const h5::Group run = root.OpenGroup(run_path);
    if (!RunGroupIsWhole(run)) return;
    if (const auto status = ParseRunStatus(run.GetAttrString("status")))
      stored = StoredRun{job_id, *status, run.HasAttr("wall_seconds") ? run.GetAttrDouble("wall_seconds") : 0.0};
  });
  if (!unknown_format.empty()) throw UnknownFormat(unknown_format);
  return readable ? stored : std::nullopt;
}

std::vector<StoredRun> RunStore::StoredRuns() const {
  std::vector<StoredRun> runs;
  for (const std::string& name : NamesIn(directory_)) {
    if (name.size() != 19 || name.compare(16, 3, ".h5") != 0) continue;  // <16 hex>.h5 only
    const std::string id = name.substr(0, 16);
    if (auto run = ReadStoredRun(PathOf(id), id)) runs.push_back(*run);
  }
  std::sort(runs.begin(), runs.end(), [](const StoredRun& a, const StoredRun& b) { return a.job_id < b.job_id; });
  return runs;
}

std::vector<std::string> RunStore::CheckpointedJobs() const {
  std::vector<std::string> ids;
  const std::string suffix = ".checkpoint.h5";
  for (const std::string& name : NamesIn(directory_)) {
    if (name.size() != 16 + suffix.size() || name.compare(16, suffix.size(), suffix) != 0) continue;
    const std::string id = name.substr(0, 16);
    if (!FileExists(PathOf(id))) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

void RunStore::Write(const JobDef& job, const RunOutput& output, const RunMeta& meta,
                     const AnalysisDef& analysis) const {
  WriteRunFile(PathOf(JobId(job)), job, output, meta, analysis);
}

void RunStore::RemoveLeftovers() const {
  for (const std::string& name : NamesIn(directory_))
    if (name.find(".tmp.") != std::string::npos) std::remove((directory_ + "/" + name).c_str());
}

void RunStore::SetAside(const std::string& job_id) const {
  const std::string path = PathOf(job_id);
  for (int n = 1;; ++n) {
    const std::string aside = path + ".retried-" + std::to_string(n);
    if (FileExists(aside)) continue;
    if (std::rename(path.c_str(), aside.c_str()) != 0)
      throw std::runtime_error("rename " + path + ": " + std::strerror(errno));
    return;
  }
}

std::optional<std::string> RunStore::ReadSweepText() const {
  std::ifstream in(directory_ + "/sweep.json");
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void RunStore::WriteSweepText(const std::string& text) const {
  const std::string path = directory_ + "/sweep.json";
  const std::string temporary = TemporaryPathFor(path);
  WriteOrRemove(path, temporary, [&] {
    std::ofstream out(temporary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(std::strerror(errno));
    CommitFile(temporary, path);
  });
}

}  // namespace ss
