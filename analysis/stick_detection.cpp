#include "analysis/stick_detection.h"

#include <cmath>
#include <stdexcept>

namespace ss {

namespace {
// Slack on the minimum duration, relative to it: far above double rounding of recorded times
// (~1e-12 for t ~ 1e4), far below any sampling interval.
constexpr double kDurationRelativeSlack = 1e-9;
}  // namespace

std::vector<Stick> DetectSticks(const std::vector<double>& time, const std::vector<double>& omega,
                                double omega_threshold, double min_duration) {
  if (time.size() != omega.size()) {
    throw std::invalid_argument("DetectSticks: time and omega have different lengths");
  }
  if (!(omega_threshold > 0.0)) {
    throw std::invalid_argument("DetectSticks: omega_threshold must be > 0");
  }
  if (!(min_duration >= 0.0)) {
    throw std::invalid_argument("DetectSticks: min_duration must be >= 0");
  }
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (!(time[i] > time[i - 1])) {
      throw std::invalid_argument("DetectSticks: time must be strictly increasing");
    }
  }

  const double min_kept = min_duration * (1.0 - kDurationRelativeSlack);
  std::vector<Stick> sticks;
  const std::size_t n = time.size();
  std::size_t i = 0;
  while (i < n) {
    if (!(std::fabs(omega[i]) < omega_threshold)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && std::fabs(omega[j + 1]) < omega_threshold) {
      ++j;
    }
    if (time[j] - time[i] >= min_kept) {
      sticks.push_back(Stick{i, j, time[i], time[j]});
    }
    i = j + 1;
  }
  return sticks;
}

}  // namespace ss
