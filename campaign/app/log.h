// The one logger of the executable (spdlog): every line on stderr begins with an ISO 8601 UTC
// timestamp and the MPI rank, "2025-01-31T12:00:00.123Z rank 2 ...", so that the merged output
// of a long Slurm job says when and where each line was written.
#pragma once

#include <string>
#include <vector>

namespace ss {

// Until called the rank is 0; a campaign sets it once MPI has started.
void SetLogRank(int rank);
void Log(const std::string& line);
// One entry: the heading, then each problem on its own indented line.
void LogProblems(const std::string& heading, const std::vector<std::string>& problems);

}  // namespace ss
