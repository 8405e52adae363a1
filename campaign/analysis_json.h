// Analysis settings as JSON: the sweep's "analysis" block and what the master sends a worker.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/analysis_settings.h"

namespace ss {

nlohmann::json AnalysisToJson(const AnalysisDef& def);
// Fields not given keep their defaults; throws std::invalid_argument naming an unknown key.
AnalysisDef AnalysisFromJson(const nlohmann::json& j);

}  // namespace ss
