#include "campaign/spec/analysis_json.h"

#include <type_traits>

#include "campaign/spec/json_text.h"
#include "campaign/spec/json_values.h"

namespace ss {

namespace {

// Every field once: name and member, so the two directions cannot drift apart.
template <typename Visit>
void ForEachField(AnalysisDef& d, Visit visit) {
  visit("omega_threshold", d.omega_threshold);
  visit("min_stick_duration", d.min_stick_duration);
  visit("skip_revolutions", d.skip_revolutions);
  visit("velocity_bins", d.velocity_bins);
  visit("velocity_min", d.velocity_min);
  visit("velocity_max", d.velocity_max);
  visit("force_bins", d.force_bins);
  visit("force_min", d.force_min);
  visit("force_max", d.force_max);
  visit("min_sticks_for_statistics", d.min_sticks_for_statistics);
  visit("velocity_frame_interval", d.velocity_frame_interval);
}

}  // namespace

nlohmann::json AnalysisToJson(const AnalysisDef& def) {
  nlohmann::json j = nlohmann::json::object();
  AnalysisDef copy = def;
  ForEachField(copy, [&](const char* key, const auto& value) { j[key] = value; });
  return j;
}

AnalysisDef AnalysisFromJson(const nlohmann::json& j, std::vector<std::string>& problems) {
  AnalysisDef def;
  const nlohmann::json known = AnalysisToJson(def);
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.contains(it.key())) problems.push_back("analysis." + it.key() + ": unknown key");
  ForEachField(def, [&](const char* key, auto& value) {
    if (!j.contains(key)) return;
    const nlohmann::json& v = j.at(key);
    using Value = std::decay_t<decltype(value)>;
    constexpr bool is_int = std::is_integral_v<Value>;
    std::optional<Value> read;
    if constexpr (is_int) {
      if (v.is_number_integer()) read = WholeNumber<Value>(v);  // in range, or not at all
    } else if (v.is_number()) {
      read = v.get<Value>();
    }
    if (read)
      value = *read;
    else
      problems.push_back(std::string("analysis.") + key + ": expected " + (is_int ? "an integer" : "a number") +
                         ", got " + v.dump());
  });
  return def;
}

const std::vector<std::string>& AnalysisKeys() {
  static const std::vector<std::string> keys = [] {
    const nlohmann::json defaults = AnalysisToJson(AnalysisDef{});
    std::vector<std::string> k;
    for (const auto& item : defaults.items()) k.push_back(item.key());
    return k;
  }();
  return keys;
}

bool SameAnalysis(const AnalysisDef& a, const AnalysisDef& b) { return AnalysisToJson(a) == AnalysisToJson(b); }

AnalysisDef AnalysisWithChanges(const std::string& sweep_text, const AnalysisChanges& changes,
                                std::vector<std::string>& problems) {
  nlohmann::json block = nlohmann::json::object();
  if (!sweep_text.empty()) block = nlohmann::json::parse(sweep_text).value("analysis", block);
  const nlohmann::json values = AnalysisToJson(changes.values);
  for (const std::string& key : changes.keys) block[key] = values.at(key);
  return AnalysisFromJson(block, problems);
}

}  // namespace ss
