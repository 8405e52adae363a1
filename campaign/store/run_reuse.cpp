#include "campaign/store/run_reuse.h"

#include <fstream>
#include <map>
#include <stdexcept>

#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/format_version.h"
#include "campaign/spec/analysis_json.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/archive.h"

namespace ss {

namespace {

// The done runs an archive file holds whole: with their analysis, and, unless it is a slim copy,
// with their series and a matching content digest (a slim copy's digests describe the series).
std::set<std::string> DoneRunsIn(const ReuseSource& source) {
  std::set<std::string> done;
  h5::IsReadableHdf5(source.archive, [&](const h5::Group& root) {
    const h5::Group runs = root.OpenGroup("runs");
    for (const std::string& id : runs.Children()) {
      const h5::Group run = runs.OpenGroup(id);
      const bool whole = source.slim ? run.HasAttr("status") && run.Has("analysis") : RunGroupIsWhole(run);
      if (whole && run.GetAttrString("status") == ToString(RunStatus::kDone)) done.insert(id);
    }
  });
  return done;
}

}  // namespace

std::vector<ReuseSource> ReuseSources(const std::vector<std::string>& archives) {
  std::vector<ReuseSource> sources;
  for (const std::string& archive : archives) {
    ReuseSource source{archive, RunStore(archive + ".runs"), "", false};
    if (const auto text = source.run_folder->ReadSweepText()) {
      source.sweep_text = *text;
    } else if (IsCampaignArchive(archive)) {
      source.run_folder.reset();
      source.slim = IsSlimCopy(archive);
      source.sweep_text = OpenFormatFile(archive).Root().OpenGroup("campaign").GetAttrString("sweep_json");
    } else {
      throw std::runtime_error("--reuse " + archive + ": no campaign there (" + source.run_folder->directory() +
                               "/sweep.json is missing, and " + archive + " is no campaign archive)");
    }
    sources.push_back(std::move(source));
  }
  return sources;
}

std::vector<ReusableRun> FindReusableRuns(const std::vector<std::string>& job_ids, const std::set<std::string>& stored,
                                          const std::vector<ReuseSource>& sources, const AnalysisDef& analysis,
                                          std::vector<std::string>& notes) {
  std::vector<const ReuseSource*> alike;
  std::map<const ReuseSource*, std::set<std::string>> archived;  // the done runs of each archive-file source
  for (const ReuseSource& source : sources) {
    SweepDef sweep;
    try {
      sweep = ParseSweepText(source.sweep_text);
    } catch (const std::exception& e) {
      notes.push_back(source.archive + ": its sweep cannot be read (" + e.what() + "); nothing taken from it");
      continue;
    }
    if (!SameAnalysis(sweep.analysis, analysis)) {
      notes.push_back(source.archive + ": analysed under other settings; nothing taken from it");
      continue;
    }
    alike.push_back(&source);
    if (!source.run_folder) archived[&source] = DoneRunsIn(source);
  }
  std::vector<ReusableRun> runs;
  std::map<const ReuseSource*, int> from_slim;
  for (const std::string& id : job_ids) {
    if (stored.count(id)) continue;
    for (const ReuseSource* source : alike) {
      if (source->run_folder) {
        const std::string path = source->run_folder->PathOf(id);
        if (!FileExists(path)) continue;
        const auto run = ReadStoredRun(path, id);
        if (!run || run->status != RunStatus::kDone) continue;
      } else if (!archived[source].count(id)) {
        continue;
      }
      runs.push_back({id, source});
      if (source->slim) ++from_slim[source];
      break;
    }
  }
  for (const auto& [source, n] : from_slim)
    notes.push_back(source->archive + " is a slim copy: its " + std::to_string(n) +
                    " run(s) come without their time series (marked series_dropped; they cannot be analysed again)");
  return runs;
}

void CopyRunInto(const RunStore& store, const ReusableRun& run) {
  const ReuseSource& source = *run.source;
  if (!source.run_folder) {
    h5::File file = OpenFormatFile(source.archive);
    ImportArchivedRun(file.Root().OpenGroup("runs"), run.job_id, store,
                      source.slim ? source.archive.substr(source.archive.find_last_of('/') + 1) : "");
    return;
  }
  const std::string source_path = source.run_folder->PathOf(run.job_id);
  const std::string path = store.PathOf(run.job_id);
  const std::string temporary = TemporaryPathFor(path);
  WriteOrRemove(path, temporary, [&] {
    std::ifstream in(source_path, std::ios::binary);
    std::ofstream out(temporary, std::ios::binary);
    out << in.rdbuf();
    out.close();
    if (!in || !out) throw std::runtime_error("copying " + source_path + " failed");
    CommitFile(temporary, path);
  });
}

}  // namespace ss
