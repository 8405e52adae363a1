#include "campaign/store/run_reuse.h"

#include <fstream>
#include <stdexcept>

#include "campaign/spec/analysis_json.h"
#include "campaign/spec/json_text.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/atomic_file.h"
#include "campaign/store/storage_error.h"

namespace ss {

std::vector<RunStore> ReuseSources(const std::vector<std::string>& archives) {
  std::vector<RunStore> sources;
  for (const std::string& archive : archives) {
    RunStore source(archive + ".runs");
    if (!source.ReadSweepText())
      throw std::runtime_error("--reuse " + archive + ": no campaign there (" + source.directory() +
                               "/sweep.json is missing)");
    sources.push_back(source);
  }
  return sources;
}

std::vector<ReusableRun> FindReusableRuns(const std::vector<std::string>& job_ids, const std::set<std::string>& stored,
                                          const std::vector<RunStore>& sources, const AnalysisDef& analysis,
                                          std::vector<std::string>& notes) {
  std::vector<const RunStore*> alike;
  for (const RunStore& source : sources) {
    SweepDef sweep;
    try {
      sweep = ParseSweep(ParseJsonText(*source.ReadSweepText()));
    } catch (const std::exception& e) {
      notes.push_back(source.directory() + ": its sweep.json cannot be read (" + e.what() + "); nothing taken from it");
      continue;
    }
    if (AnalysisToJson(sweep.analysis) == AnalysisToJson(analysis))
      alike.push_back(&source);
    else
      notes.push_back(source.directory() + ": analysed under other settings; nothing taken from it");
  }
  std::vector<ReusableRun> runs;
  for (const std::string& id : job_ids) {
    if (stored.count(id)) continue;
    for (const RunStore* source : alike) {
      const std::string path = source->PathOf(id);
      if (!FileExists(path)) continue;
      const auto run = ReadStoredRun(path, id);
      if (!run || run->status != RunStatus::kDone) continue;
      runs.push_back({id, path});
      break;
    }
  }
  return runs;
}

void CopyRunInto(const RunStore& store, const ReusableRun& run) {
  const std::string path = store.PathOf(run.job_id);
  const std::string temporary = TemporaryPathFor(path);
  WriteOrRemove(path, temporary, [&] {
    std::ifstream in(run.source_path, std::ios::binary);
    std::ofstream out(temporary, std::ios::binary);
    out << in.rdbuf();
    out.close();
    if (!in || !out) throw std::runtime_error("copying " + run.source_path + " failed");
    CommitFile(temporary, path);
  });
}

}  // namespace ss
