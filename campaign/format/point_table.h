// An archive's /campaign/table: one row per parameter point with a finished run, in sweep order,
// aggregated over its seeds (means, standard errors, pooled PDFs), under the sweep's analysis.
#pragma once

#include <map>
#include <string>

#include "analysis/run_statistics.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/run_outcome.h"
#include "campaign/spec/sweep.h"

namespace ss {

// What a table shows, by job id and status: a table whose runs_hash differs is stale.
std::string PointTableRunsHash(const std::map<std::string, RunStatus>& status);

// Writes campaign/table, replacing any table there, from each run's status and statistics; then
// the campaign group's content digest.
void WritePointTable(h5::Group& campaign, const SweepDef& sweep, const std::map<std::string, RunStatus>& status,
                     const std::map<std::string, RunStatistics>& stats);

}  // namespace ss
