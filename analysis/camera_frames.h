// The intruder's velocity as the experiment measures it (paper, Sec. II): its cameras take an
// image every 0.02 s, and a velocity is the change of the intruder's angle between two frames.
#pragma once

#include <vector>

namespace ss {

// A velocity series: one angular velocity per time, the times strictly increasing.
struct VelocitySeries {
  std::vector<double> time;   // sqrt(d/g)
  std::vector<double> omega;  // rad per time unit
};

// Frames at t_k = t0 + k T (k = 0, 1, ..., K; t0 = time.front(), t_K the last within
// time.back()), theta at each frame interpolated linearly between the two recorded samples around
// it (the sample itself when a frame falls on one). Velocity k is (theta(t_{k+1}) - theta(t_k)) / T,
// the mean over the frame interval, and its time is the interval's middle, t0 + (k + 1/2) T: so
// K + 1 frames give K velocities, one frame or none gives an empty series, and a run of them lasts
// a whole number of frame intervals.
// Throws std::invalid_argument when the lengths differ, time is not strictly increasing, or
// frame_interval is not finite and > 0.
VelocitySeries CameraFrameVelocity(const std::vector<double>& time, const std::vector<double>& theta,
                                   double frame_interval);

// The longest time between two consecutive recorded samples; 0 with fewer than two.
double LongestRecordedInterval(const std::vector<double>& time);

// Whether frames every frame_interval each span at least one recorded interval (with a relative
// 1e-9 of slack for the rounding in recorded times: t = k * 0.1 has steps of 0.10000000000000003).
// Finer frames would only interpolate between the same two samples.
bool FramesSpanRecordedInterval(double frame_interval, double recorded_interval);

}  // namespace ss
