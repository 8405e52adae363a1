// Statistics window by window of drive revolutions, on constructed series.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/window_statistics.h"

namespace ss {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kDrive = 0.00432;

// One drive revolution sampled every 0.1 time units: the intruder stuck for its first half
// (omega 0, the force rising), then moving at the drive speed.
struct Series {
  std::vector<double> time, theta, intruder, omega, force;  // theta: the drive's; intruder: its angle
};
Series StuckThenMoving() {
  Series s;
  const double revolution = kTwoPi / kDrive;
  for (int i = 0; i * 0.1 < revolution; ++i) {
    const double t = i * 0.1;
    s.time.push_back(t);
    s.theta.push_back(kDrive * t);
    const bool stuck = t < 0.5 * revolution;
    s.intruder.push_back(stuck ? 0.0 : kDrive * (t - 0.5 * revolution));
    s.omega.push_back(stuck ? 0.0 : kDrive);
    s.force.push_back(stuck ? t : 10.0);
  }
  return s;
}

TEST(WindowStatistics, HalfRevolutionWindowsSeparateAStickFromTheFlowAfterIt) {
  const Series s = StuckThenMoving();
  AnalysisDef def;
  const double bin = (def.velocity_max - def.velocity_min) / def.velocity_bins;  // the mode's resolution
  const std::vector<WindowStatistics> w =
      StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, def, 0.5);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].revolution_begin, 0.0);
  EXPECT_EQ(w[0].revolution_end, 0.5);
  EXPECT_EQ(w[0].n_sticks, 1);
  EXPECT_DOUBLE_EQ(w[0].stuck_fraction, 1.0);
  EXPECT_NEAR(w[0].velocity_mode, 0.0, bin);
  EXPECT_DOUBLE_EQ(w[0].creep_velocity, 0.0);
  EXPECT_NEAR(w[0].slack_stuck_fraction, 1.0 / w[0].samples, 1e-12) << "the force is zero at t = 0 only";
  EXPECT_EQ(w[1].n_sticks, 0);
  EXPECT_DOUBLE_EQ(w[1].stuck_fraction, 0.0);
  EXPECT_NEAR(w[1].velocity_mode, kDrive, bin);
  EXPECT_DOUBLE_EQ(w[1].mean_force, 10.0);
  EXPECT_EQ(w[1].slack_stuck_fraction, 0.0);
  EXPECT_TRUE(std::isnan(w[1].creep_velocity));
  EXPECT_EQ(w[0].below_threshold_fraction, 1.0);
  EXPECT_EQ(w[0].near_drive_fraction, 0.0);
  EXPECT_EQ(w[1].below_threshold_fraction, 0.0);
  EXPECT_EQ(w[1].near_drive_fraction, 1.0);
  EXPECT_EQ(w[0].samples + w[1].samples, s.time.size());
  EXPECT_NEAR(w[1].revolution_end, 1.0, 1e-4) << "the last window ends at the last sample";
}

TEST(WindowStatistics, OneWholeWindowIsTheRunWithoutItsTransientCut) {
  const Series s = StuckThenMoving();
  AnalysisDef def;
  const std::vector<WindowStatistics> w =
      StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, def, 2.0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NEAR(w[0].stuck_fraction, 0.5, 1e-4);
  EXPECT_THROW(StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, def, 0.0),
               std::invalid_argument);
  EXPECT_THROW(StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, def, 1.0, -1.0),
               std::invalid_argument);
}

TEST(WindowStatistics, WindowsStartWhereAsked) {
  const Series s = StuckThenMoving();
  const std::vector<WindowStatistics> w =
      StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, AnalysisDef{}, 0.25, 0.5);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].revolution_begin, 0.5);
  EXPECT_EQ(w[0].revolution_end, 0.75);
  EXPECT_DOUBLE_EQ(w[0].stuck_fraction, 0.0) << "the stick before revolution 0.5 is left out";
}

// The two shares studies/paper_reduced's stuck_by_half_revolution.py computed in Python: every
// sample counts, in a stick or not. 1000 samples in one window, omega cycling through 0, half the
// threshold backwards, the threshold itself, the drive speed and the drive speed backwards: 2 of
// 5 below the threshold (strictly, and by |omega|), 1 of 5 near the drive (by omega's sign), and
// no stick (every rest is 2 samples, 0.1 time units, short of min_stick_duration).
TEST(WindowStatistics, BelowThresholdAndNearDriveCountEverySampleNotOnlySticks) {
  const AnalysisDef def;
  const double cycle[] = {0.0, -0.5 * def.omega_threshold, def.omega_threshold, kDrive, -kDrive};
  Series s;
  for (int i = 0; i < 1000; ++i) {
    s.time.push_back(i * 0.1);
    s.theta.push_back(kDrive * i * 0.1);
    s.intruder.push_back(0.0);
    s.omega.push_back(cycle[i % 5]);
    s.force.push_back(1.0);
  }
  const std::vector<WindowStatistics> w =
      StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, def, 1.0);
  ASSERT_EQ(w.size(), 1u);
  ASSERT_EQ(w[0].samples, 1000u);
  EXPECT_EQ(w[0].below_threshold_fraction, 0.4);
  EXPECT_EQ(w[0].near_drive_fraction, 0.2);
  EXPECT_EQ(w[0].n_sticks, 0);
  EXPECT_EQ(w[0].stuck_fraction, 0.0) << "stuck_fraction counts only sticks of min_stick_duration";
  EXPECT_THROW(StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, 0.0, def, 1.0), std::invalid_argument);
}

// Each window measures the camera velocity on its own frames, from its first sample.
TEST(WindowStatistics, CameraFramesAreTheWindowsOwn) {
  Series s = StuckThenMoving();
  for (double& w : s.omega) w = 1.0;  // never stuck: the frames must not read it
  AnalysisDef def;
  def.velocity_frame_interval = kCameraFrameInterval;
  const std::vector<WindowStatistics> w =
      StatisticsByWindow(s.time, s.theta, s.intruder, s.omega, s.force, kDrive, def, 0.5);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].n_sticks, 1);
  EXPECT_DOUBLE_EQ(w[0].stuck_fraction, 1.0);
  EXPECT_EQ(w[1].n_sticks, 0);
  EXPECT_NEAR(w[1].velocity_mode, kDrive, (def.velocity_max - def.velocity_min) / def.velocity_bins);
}

}  // namespace
}  // namespace ss
