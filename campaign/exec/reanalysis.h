// Recomputing the analysis of stored runs under other settings, without rerunning anything.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "analysis/run_statistics.h"
#include "campaign/spec/analysis_json.h"

namespace ss {

// What a stickslip file holds: no runs, one run's file (of `stickslip run` or a campaign's run
// folder), or a campaign's archive (it has /campaign).
enum class StoredFile { kNoRuns, kRunFile, kArchive };
StoredFile KindOfStoredFile(const std::string& path);

// The settings a re-analysis of the file uses: an archive's sweep's analysis block, a run file's
// defaults, with `changes` applied. Throws naming any bad key or value.
AnalysisDef ReanalysisSettings(const std::string& path, const AnalysisChanges& changes);

// The runs in the file that have no series to analyse again (taken from a slim copy: run_file.h,
// kSeriesDropped).
std::vector<std::string> RunsWithoutSeries(const std::string& path);

// Every run in the file at `path` analysed again under `def`, in place. In an archive, the sweep
// text's analysis block and the point table follow, so the file says what it holds. Returns the
// statistics by job id.
std::map<std::string, RunStatistics> ReanalyzeFile(const std::string& path, const AnalysisDef& def);

}  // namespace ss
