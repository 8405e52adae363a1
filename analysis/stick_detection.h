// Sticking periods of the intruder (paper, Sec. III A): "series of consecutive data points in
// the intruder velocity that fall below threshold 0.04 rad/s for a duration of at least 0.4 s".
#pragma once

#include <cstddef>
#include <vector>

namespace ss {

struct Stick {
  std::size_t first = 0;  // index of the first stuck sample (inclusive)
  std::size_t last = 0;   // index of the last stuck sample (inclusive)
  double t_begin = 0.0;   // time[first], sqrt(d/g)
  double t_end = 0.0;     // time[last], sqrt(d/g)

  double Duration() const { return t_end - t_begin; }
};

// The exact definition used here:
// - sample i is stuck when |omega[i]| < omega_threshold (strictly; a NaN sample is not stuck);
// - a stick is a maximal run first..last of consecutive stuck samples, i.e. sample first-1 (if
//   any) and sample last+1 (if any) are not stuck;
// - its duration is time[last] - time[first] (so one isolated stuck sample lasts 0), and the run
//   is kept when duration >= min_duration. The comparison allows a relative 1e-9 of
//   min_duration, so that a run lasting exactly the minimum is not lost to rounding in the
//   recorded times (t = k * 0.1 gives t[162] - t[51] < 11.1 in double precision);
// - a run touching the first or the last sample counts like any other (it may have been cut
//   short by the start or end of the series; callers that mind can test first == 0).
// Sticks come back in time order. Throws std::invalid_argument when the lengths differ, time is
// not strictly increasing, omega_threshold <= 0 or min_duration < 0 (or either is NaN).
std::vector<Stick> DetectSticks(const std::vector<double>& time, const std::vector<double>& omega,
                                double omega_threshold, double min_duration);

}  // namespace ss
