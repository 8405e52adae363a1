#include "analysis/stick_release.h"

#include <limits>

namespace ss {

namespace {

StickRelease ReleaseFrom(std::size_t start, const std::vector<double>& time, const std::vector<double>& theta,
                         const std::vector<double>& force) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = start; i < time.size(); ++i)
    if (theta[i] - theta[start] > kReleaseAdvance) return {time[start], time[i], force[i]};
  return {time[start], kNaN, kNaN};
}

}  // namespace

std::vector<StickRelease> ReleasesFromSavePoints(const std::vector<std::int64_t>& step, const std::vector<double>& time,
                                                 const std::vector<double>& theta_intruder,
                                                 const std::vector<double>& force, std::int64_t save_interval) {
  std::vector<StickRelease> releases;
  if (time.empty()) return releases;
  releases.push_back(ReleaseFrom(0, time, theta_intruder, force));
  if (save_interval <= 0) return releases;
  // The first save point after the first sample.
  std::int64_t next = (step.front() / save_interval + 1) * save_interval;
  for (std::size_t i = 1; i < step.size(); ++i) {
    if (step[i] < next) continue;
    releases.push_back(ReleaseFrom(i, time, theta_intruder, force));
    next = (step[i] / save_interval + 1) * save_interval;
  }
  return releases;
}

}  // namespace ss
