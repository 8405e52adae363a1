// Runs another campaign already did, taken instead of running them again
// (`stickslip campaign ... --reuse OTHER.h5`). A job is its JobId: the same id is the same
// physics and method, bit for bit, so the other campaign's run file is this campaign's run. It is
// taken only when that campaign analysed it under the same analysis settings, since a run file
// carries its analysis; it is copied whole, so the source is never touched.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "campaign/store/run_store.h"

namespace ss {

struct ReusableRun {
  std::string job_id;
  std::string source_path;  // the other campaign's run file
};

// The run folder of each source archive (ARCHIVE.runs with its sweep.json); throws naming the
// first source that is not a campaign's, before any work.
std::vector<RunStore> ReuseSources(const std::vector<std::string>& archives);

// For each job of `job_ids` not in `stored`, the first source holding a valid run file of it that
// finished ("done"), from a campaign whose analysis settings are `analysis`. A source analysed
// otherwise is passed over, and said in `notes`.
std::vector<ReusableRun> FindReusableRuns(const std::vector<std::string>& job_ids, const std::set<std::string>& stored,
                                          const std::vector<RunStore>& sources, const AnalysisDef& analysis,
                                          std::vector<std::string>& notes);

// Copies the run file into `store` whole or not at all (a temporary, fsynced, renamed).
void CopyRunInto(const RunStore& store, const ReusableRun& run);

}  // namespace ss
