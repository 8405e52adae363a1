#include "campaign/analysis_json.h"

#include <stdexcept>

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
}

}  // namespace

nlohmann::json AnalysisToJson(const AnalysisDef& def) {
  nlohmann::json j = nlohmann::json::object();
  AnalysisDef copy = def;
  ForEachField(copy, [&](const char* key, const auto& value) { j[key] = value; });
  return j;
}

AnalysisDef AnalysisFromJson(const nlohmann::json& j) {
  AnalysisDef def;
  std::size_t known = 0;
  ForEachField(def, [&](const char* key, auto& value) {
    if (j.contains(key)) value = j.at(key).get<std::decay_t<decltype(value)>>(), ++known;
  });
  if (known != j.size()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!AnalysisToJson(AnalysisDef{}).contains(it.key()))
        throw std::invalid_argument("analysis." + it.key() + ": unknown key");
  }
  return def;
}

}  // namespace ss
