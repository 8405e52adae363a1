#include "analysis/camera_frames.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace ss {

namespace {
// As the stick detection's slack: far above double rounding of recorded times, far below any
// sampling interval.
constexpr double kIntervalRelativeSlack = 1e-9;
}  // namespace

VelocitySeries CameraFrameVelocity(const std::vector<double>& time, const std::vector<double>& theta,
                                   double frame_interval) {
  if (time.size() != theta.size()) {
    throw std::invalid_argument("CameraFrameVelocity: time and theta have different lengths");
  }
  if (!(frame_interval > 0.0) || !std::isfinite(frame_interval)) {
    throw std::invalid_argument("CameraFrameVelocity: frame_interval must be finite and > 0");
  }
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (!(time[i] > time[i - 1])) {
      throw std::invalid_argument("CameraFrameVelocity: time must be strictly increasing");
    }
  }

  VelocitySeries v;
  if (time.size() < 2) return v;
  const double t0 = time.front();
  // Frame times are t0 + k T, never a running sum, so that rounding does not drift over a run.
  std::size_t frames = static_cast<std::size_t>(std::floor((time.back() - t0) / frame_interval)) + 1;
  while (frames > 1 && t0 + static_cast<double>(frames - 1) * frame_interval > time.back()) --frames;

  std::vector<double> angle(frames);
  std::size_t i = 0;  // time[i] <= frame time <= time[i + 1]
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = t0 + static_cast<double>(k) * frame_interval;
    while (i + 2 < time.size() && time[i + 1] <= t) ++i;
    const double fraction = (t - time[i]) / (time[i + 1] - time[i]);
    angle[k] = t == time[i + 1] ? theta[i + 1] : theta[i] + (theta[i + 1] - theta[i]) * fraction;
  }
  for (std::size_t k = 0; k + 1 < frames; ++k) {
    v.time.push_back(t0 + (static_cast<double>(k) + 0.5) * frame_interval);
    v.omega.push_back((angle[k + 1] - angle[k]) / frame_interval);
  }
  return v;
}

double LongestRecordedInterval(const std::vector<double>& time) {
  double longest = 0.0;
  for (std::size_t i = 1; i < time.size(); ++i) longest = std::fmax(longest, time[i] - time[i - 1]);
  return longest;
}

bool FramesSpanRecordedInterval(double frame_interval, double recorded_interval) {
  return frame_interval >= recorded_interval * (1.0 - kIntervalRelativeSlack);
}

}  // namespace ss
