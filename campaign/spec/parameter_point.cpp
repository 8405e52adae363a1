#include "campaign/spec/parameter_point.h"

#include "campaign/spec/job_json.h"

namespace ss {

nlohmann::json PointJson(const JobDef& job) {
  nlohmann::json j = CanonicalJson(job);
  j.erase("seed");
  return j;
}

std::string PointId(const JobDef& job) { return Fnv1a64Hex(PointJson(job).dump()); }

}  // namespace ss
