// When a held intruder lets go: from a start time, the first sample at which it has advanced
// kReleaseAdvance past its angle at the start. A continuation of a saved state (stickslip run
// --from) and the run the state came from, compared from the same save point, say which solver
// lets a jammed intruder go first (studies: jam swap).
#pragma once

#include <cstdint>
#include <vector>

namespace ss {

// Far above a stuck intruder's creep over a stick (1e-5 rad per time unit for ~100 time units),
// far below a slip's advance (tenths of a radian).
constexpr double kReleaseAdvance = 0.05;  // rad

struct StickRelease {
  double start = 0.0;  // time units, the start's sample
  double time = 0.0;   // time units, the first sample with theta - theta(start) > kReleaseAdvance; NaN: none
  double force = 0.0;  // m g, the spring force then; NaN: none
};

// From each start: the run's first sample, and every later save point (step a multiple of
// save_interval, at the first sample at or after it; none with save_interval <= 0), in time
// order. The release is looked for to the end of the series.
std::vector<StickRelease> ReleasesFromSavePoints(const std::vector<std::int64_t>& step, const std::vector<double>& time,
                                                 const std::vector<double>& theta_intruder,
                                                 const std::vector<double>& force, std::int64_t save_interval);

}  // namespace ss
