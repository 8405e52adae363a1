// Analysis settings as JSON: the sweep's "analysis" block and what the master sends a worker.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/analysis_settings.h"

namespace ss {

nlohmann::json AnalysisToJson(const AnalysisDef& def);
// Fields not given keep their defaults. Every unknown key and wrong type is added to `problems`
// as "analysis.<key>: ..."; the field keeps its default then.
AnalysisDef AnalysisFromJson(const nlohmann::json& j, std::vector<std::string>& problems);

}  // namespace ss
