#include "campaign/spec/parameter_point.h"

#include <algorithm>

#include "campaign/spec/job_json.h"
#include "campaign/spec/json_values.h"

namespace ss {

nlohmann::json PointJson(const JobDef& job) {
  nlohmann::json j = CanonicalJson(job);
  j.erase("seed");
  return j;
}

std::string PointJsonText(const JobDef& job) { return PointJson(job).dump(); }

std::string PointId(const JobDef& job) { return Fnv1a64Hex(PointJsonText(job)); }

std::vector<std::string> PointDifferences(const std::vector<std::string>& point_texts,
                                          const std::vector<std::string>& shown) {
  std::vector<nlohmann::json> points;
  for (const std::string& text : point_texts) points.push_back(nlohmann::json::parse(text));
  std::vector<std::string> labels(points.size());
  if (points.empty()) return labels;
  std::vector<std::string> keys;
  for (const nlohmann::json& p : points)
    for (const auto& item : p.items()) keys.push_back(item.key());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  for (const std::string& key : keys) {
    if (std::find(shown.begin(), shown.end(), key) != shown.end()) continue;
    const auto value = [&](const nlohmann::json& p) {
      if (!p.contains(key)) return std::string("-");
      return p[key].is_string() ? p[key].get<std::string>() : p[key].dump();
    };
    const std::string first = value(points[0]);
    if (std::all_of(points.begin(), points.end(), [&](const nlohmann::json& p) { return value(p) == first; })) continue;
    for (std::size_t i = 0; i < points.size(); ++i)
      labels[i] += (labels[i].empty() ? "" : " ") + key + "=" + value(points[i]);
  }
  return labels;
}

}  // namespace ss
