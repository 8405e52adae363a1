// Jobs, points, sweeps and analysis settings as nlohmann's JSON values: for spec's own sources
// and spec's tests only. Spec's public headers speak in structs and strings, so nlohmann-json
// stays spec's own dependency; any other target that includes this header fails the
// dependency fence (tests/dependency_fence.py).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "campaign/spec/sweep.h"
#include "core/job.h"

namespace ss {

// Validates; resolves grain counts from phi and revolutions to steps. Throws JobError listing
// every unknown key, wrong type and out-of-range value.
JobDef JobFromJson(const nlohmann::json& j);
// Every field that changes a result, fully resolved, keys sorted. Its dump() is the job's
// canonical text (CanonicalJsonText), whose hash is the job's id.
nlohmann::json CanonicalJson(const JobDef& job);
// CanonicalJson(job) without "seed".
nlohmann::json PointJson(const JobDef& job);

nlohmann::json AnalysisToJson(const AnalysisDef& def);
// Fields not given keep their defaults. Every unknown key and wrong type is added to `problems`
// as "analysis.<key>: ..."; the field keeps its default then.
AnalysisDef AnalysisFromJson(const nlohmann::json& j, std::vector<std::string>& problems);

// Validates the whole sweep and every job in it; throws SweepError listing every problem found.
SweepDef ParseSweep(const nlohmann::json& sweep);

}  // namespace ss
