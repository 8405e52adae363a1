// A parameter point: everything about a job but its seed. The seeds of a point are its runs,
// pooled in the archive's seed-aggregated table (/campaign/table).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/job.h"

namespace ss {

// CanonicalJson(job) without "seed".
nlohmann::json PointJson(const JobDef& job);
// 16 hex digits: FNV-1a 64 of PointJson(job).dump(), as JobId is of the whole job.
std::string PointId(const JobDef& job);

}  // namespace ss
