// A parameter point: everything about a job but its seed. The seeds of a point are its runs,
// pooled in the archive's seed-aggregated table (/campaign/table).
#pragma once

#include <string>
#include <vector>

#include "core/job.h"

namespace ss {

// CanonicalJsonText(job) without "seed": the point_json of the archive's point table.
std::string PointJsonText(const JobDef& job);
// 16 hex digits: FNV-1a 64 of PointJsonText(job), as JobId is of the whole job.
std::string PointId(const JobDef& job);

// Per point (its PointJsonText), what sets it apart from the others beyond the keys in `shown`: "key=value" (a string
// unquoted) for each top-level key whose value is not the same at every point, in key order,
// joined by spaces; empty where nothing else differs. Two validation settings at one (phi, mu,
// dt, iterations), e.g. "save_interval=0" and "intruder_spin=free", would otherwise print as
// identical rows.
std::vector<std::string> PointDifferences(const std::vector<std::string>& point_texts,
                                          const std::vector<std::string>& shown);

}  // namespace ss
