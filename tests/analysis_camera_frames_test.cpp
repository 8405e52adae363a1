// The experiment's camera velocity: frames on a grid from the first sample, the angle
// interpolated linearly between recorded samples, differenced between consecutive frames.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/camera_frames.h"

namespace ss {
namespace {

// Samples every dt from t0; theta = theta0 + speed * t. Dyadic arguments keep every value exact.
void Linear(std::size_t n, double t0, double dt, double theta0, double speed, std::vector<double>& time,
            std::vector<double>& theta) {
  time.clear(), theta.clear();
  for (std::size_t i = 0; i < n; ++i) {
    time.push_back(t0 + static_cast<double>(i) * dt);
    theta.push_back(theta0 + speed * time.back());
  }
}

TEST(CameraFrameVelocity, ConstantSpeedGivesExactlyThatSpeedOnEveryFrame) {
  // Frames every 0.75 between samples every 0.5: most frames fall between two samples.
  std::vector<double> time, theta;
  Linear(41, 3.0, 0.5, -2.0, 0.375, time, theta);
  const VelocitySeries v = CameraFrameVelocity(time, theta, 0.75);
  ASSERT_FALSE(v.omega.empty());
  for (double w : v.omega) EXPECT_EQ(w, 0.375);

  // The paper's drive speed, sampling and frames: exact up to the rounding of the angles.
  Linear(3000, 0.0, 0.1, 1.0, 0.00432, time, theta);
  for (double w : CameraFrameVelocity(time, theta, 0.55368).omega) EXPECT_NEAR(w, 0.00432, 1e-12);
}

TEST(CameraFrameVelocity, FramesStartAtTheFirstSampleAndEndWithinTheLast) {
  // Samples on [3, 23]; frames at 3 + 0.75 k, k = 0..26 (3 + 26 * 0.75 = 22.5; 27 would be 23.25).
  std::vector<double> time, theta;
  Linear(41, 3.0, 0.5, 0.0, 1.0, time, theta);
  const VelocitySeries v = CameraFrameVelocity(time, theta, 0.75);
  ASSERT_EQ(v.time.size(), 26u);
  ASSERT_EQ(v.omega.size(), 26u);
  for (std::size_t k = 0; k < v.time.size(); ++k) EXPECT_EQ(v.time[k], 3.0 + (k + 0.5) * 0.75) << k;

  // A frame exactly on the last sample is kept: [3, 23] at frames every 0.5 has 41 frames.
  EXPECT_EQ(CameraFrameVelocity(time, theta, 0.5).omega.size(), 40u);
  // One frame, or none, gives no velocity.
  EXPECT_TRUE(CameraFrameVelocity(time, theta, 25.0).omega.empty());
  EXPECT_TRUE(CameraFrameVelocity({1.0}, {0.0}, 0.5).omega.empty());
  EXPECT_TRUE(CameraFrameVelocity({}, {}, 0.5).omega.empty());
}

TEST(CameraFrameVelocity, InterpolatesLinearlyBetweenSamples) {
  // theta rises at 1 until t = 1, then at 2: samples at 0, 0.5, 1, 1.5, 2, 2.5, 3.
  const std::vector<double> time = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  const std::vector<double> theta = {0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0};
  const VelocitySeries v = CameraFrameVelocity(time, theta, 0.75);
  // Frames at 0, 0.75, 1.5, 2.25, 3 (angles 0, 0.75, 2, 3.5, 5): the frame inside a recorded
  // interval takes the straight line between its samples; nearest-sample would give 0.5 or 1.
  ASSERT_EQ(v.omega.size(), 4u);
  EXPECT_EQ(v.omega[0], 0.75 / 0.75);
  EXPECT_DOUBLE_EQ(v.omega[1], (2.0 - 0.75) / 0.75);
  EXPECT_EQ(v.omega[2], 1.5 / 0.75);
  EXPECT_EQ(v.omega[3], 1.5 / 0.75);
}

TEST(CameraFrameVelocity, BadInputThrows) {
  std::vector<double> time, theta;
  Linear(10, 0.0, 0.5, 0.0, 1.0, time, theta);
  for (double bad : {0.0, -0.5, std::nan(""), HUGE_VAL})
    EXPECT_THROW(CameraFrameVelocity(time, theta, bad), std::invalid_argument) << bad;
  EXPECT_THROW(CameraFrameVelocity(time, std::vector<double>(9, 0.0), 0.5), std::invalid_argument);
  time[5] = time[4];
  EXPECT_THROW(CameraFrameVelocity(time, theta, 0.5), std::invalid_argument);
}

TEST(FramesSpanRecordedInterval, AllowsOnlyTheRoundingOfRecordedTimes) {
  std::vector<double> time, theta;
  Linear(1000, 0.0, 0.1, 0.0, 1.0, time, theta);  // t = k * 0.1: steps up to 0.1 + 4e-15
  const double recorded = LongestRecordedInterval(time);
  EXPECT_GT(recorded, 0.1);
  EXPECT_TRUE(FramesSpanRecordedInterval(0.1, recorded));
  EXPECT_TRUE(FramesSpanRecordedInterval(0.55368, recorded));
  EXPECT_FALSE(FramesSpanRecordedInterval(0.0999, recorded));
  EXPECT_EQ(LongestRecordedInterval({2.0}), 0.0);
  EXPECT_EQ(LongestRecordedInterval({0.0, 0.1, 0.3, 0.4}), 0.3 - 0.1);
}

}  // namespace
}  // namespace ss
