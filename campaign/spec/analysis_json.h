// Analysis settings as JSON: the sweep's "analysis" block and the ones a command line changes.
#pragma once

#include <string>
#include <vector>

#include "analysis/analysis_settings.h"

namespace ss {

// The keys of a sweep's analysis block, one per field of AnalysisDef, in key order.
const std::vector<std::string>& AnalysisKeys();

// Whether two settings are one analysis: every field equal (as JSON numbers compare), so runs
// analysed under one hold the statistics of the other.
bool SameAnalysis(const AnalysisDef& a, const AnalysisDef& b);

// Analysis settings given on a command line: the fields of `values` named by `keys` (analysis
// keys, AnalysisKeys); the others are not given.
struct AnalysisChanges {
  AnalysisDef values;
  std::vector<std::string> keys;
};
// The analysis block of `sweep_text` (empty: no sweep, AnalysisDef's defaults), with `changes`
// applied. Every unknown key and wrong type is added to `problems` as "analysis.<key>: ...".
AnalysisDef AnalysisWithChanges(const std::string& sweep_text, const AnalysisChanges& changes,
                                std::vector<std::string>& problems);

}  // namespace ss
