// Runs another campaign already did, taken instead of running them again
// (`stickslip campaign ... --reuse OTHER.h5`). A job is its JobId: the same id is the same
// physics and method, bit for bit, so the other campaign's run file is this campaign's run. It is
// taken only when that campaign analysed it under the same analysis settings, since a run file
// carries its analysis; it is copied whole, so the source is never touched.
//
// Where the other campaign's run folder is gone (a lost scratch folder), its archive file is the
// source, or the archive's slim copy (stickslip slim, format/slim_copy.h) that a results folder commits: a run taken
// from a slim copy comes without its series, marked kSeriesDropped (run_file.h), so a campaign
// need not run again what only its slim copy still records.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "campaign/store/run_store.h"

namespace ss {

struct ReuseSource {
  std::string archive;                 // as given to --reuse
  std::optional<RunStore> run_folder;  // ARCHIVE.runs with its sweep.json; else the archive file
  std::string sweep_text;
  bool slim = false;  // the archive file is a slim copy
};

struct ReusableRun {
  std::string job_id;
  const ReuseSource* source;  // one of the sources FindReusableRuns was given
};

// Each archive's run folder (ARCHIVE.runs with its sweep.json), else the archive file itself when
// it is a campaign's archive or a slim copy of one; throws naming the first that is neither,
// before any work.
std::vector<ReuseSource> ReuseSources(const std::vector<std::string>& archives);

// For each job of `job_ids` not in `stored`, the first source holding a valid run of it that
// finished ("done"), from a campaign whose analysis settings are `analysis`. A source analysed
// otherwise is passed over, and said in `notes`, as is each slim copy that gives runs.
std::vector<ReusableRun> FindReusableRuns(const std::vector<std::string>& job_ids, const std::set<std::string>& stored,
                                          const std::vector<ReuseSource>& sources, const AnalysisDef& analysis,
                                          std::vector<std::string>& notes);

// Writes the run into `store` whole or not at all (a temporary, fsynced, renamed).
void CopyRunInto(const RunStore& store, const ReusableRun& run);

}  // namespace ss
