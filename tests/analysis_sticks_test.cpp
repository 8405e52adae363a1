// Stick detection: the paper's "consecutive samples below threshold for at least the minimum
// duration", on series whose sticks are known exactly.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/stick_detection.h"

namespace ss {
namespace {

constexpr double kThreshold = 0.001444;
constexpr double kMoving = 0.00432;  // the drive speed: clearly not stuck

std::vector<double> Times(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
  return t;
}

void Stuck(std::vector<double>& omega, std::size_t first, std::size_t last, double value = 0.0) {
  for (std::size_t i = first; i <= last; ++i) omega[i] = value;
}

TEST(DetectSticks, SticksTouchingTheStartAndTheEndCount) {
  const auto t = Times(100, 0.5);
  std::vector<double> w(100, kMoving);
  Stuck(w, 0, 29);
  Stuck(w, 70, 99);
  const auto sticks = DetectSticks(t, w, kThreshold, 5.0);
  ASSERT_EQ(sticks.size(), 2u);
  EXPECT_EQ(sticks[0].first, 0u);
  EXPECT_EQ(sticks[0].last, 29u);
  EXPECT_EQ(sticks[0].t_begin, 0.0);
  EXPECT_EQ(sticks[0].t_end, 14.5);
  EXPECT_EQ(sticks[1].first, 70u);
  EXPECT_EQ(sticks[1].last, 99u);
  EXPECT_EQ(sticks[1].t_begin, 35.0);
  EXPECT_EQ(sticks[1].t_end, 49.5);
}

TEST(DetectSticks, OneSampleShortOfTheMinimumIsNotAStickExactlyAtItIs) {
  // Duration is t[last] - t[first]: 11 samples at dt = 0.5 last 5.0, 10 samples last 4.5.
  const auto t = Times(60, 0.5);
  std::vector<double> w(60, kMoving);
  Stuck(w, 5, 14);   // 10 samples, 4.5: one sample short
  Stuck(w, 30, 40);  // 11 samples, 5.0: exactly the minimum
  const auto sticks = DetectSticks(t, w, kThreshold, 5.0);
  ASSERT_EQ(sticks.size(), 1u);
  EXPECT_EQ(sticks[0].first, 30u);
  EXPECT_EQ(sticks[0].last, 40u);
  EXPECT_DOUBLE_EQ(sticks[0].Duration(), 5.0);
}

TEST(DetectSticks, StickExactlyAtTheMinimumSurvivesRoundingOfRecordedTimes) {
  // Recorded times k * 0.1 are not exact: t[162] - t[51] comes out just below 11.1. A strict
  // comparison would drop a stick of exactly the minimum duration.
  const auto t = Times(200, 0.1);
  ASSERT_LT(t[162] - t[51], 11.1) << "the rounding this test guards against did not occur";
  std::vector<double> w(200, kMoving);
  Stuck(w, 51, 162);
  auto sticks = DetectSticks(t, w, kThreshold, 11.1);
  ASSERT_EQ(sticks.size(), 1u);
  EXPECT_EQ(sticks[0].first, 51u);
  EXPECT_EQ(sticks[0].last, 162u);
  // One sample fewer (11.0) is still out.
  w[162] = kMoving;
  EXPECT_TRUE(DetectSticks(t, w, kThreshold, 11.1).empty());
}

TEST(DetectSticks, DefaultSettingsNeed112SamplesAtTheDefaultInterval) {
  const auto t = Times(400, 0.1);
  std::vector<double> w(400, kMoving);
  Stuck(w, 10, 120);   // 111 samples: 11.0 < 11.08
  Stuck(w, 200, 311);  // 112 samples: 11.1
  const auto sticks = DetectSticks(t, w, 0.001444, 11.08);
  ASSERT_EQ(sticks.size(), 1u);
  EXPECT_EQ(sticks[0].first, 200u);
  EXPECT_EQ(sticks[0].last, 311u);
}

TEST(DetectSticks, NoSticks) {
  const auto t = Times(500, 0.1);
  std::vector<double> w(500, kMoving);
  EXPECT_TRUE(DetectSticks(t, w, kThreshold, 1.0).empty());
  EXPECT_TRUE(DetectSticks({}, {}, kThreshold, 1.0).empty());
  // Isolated stuck samples shorter than the minimum are not sticks either.
  for (std::size_t i = 0; i < 500; i += 7) w[i] = 0.0;
  EXPECT_TRUE(DetectSticks(t, w, kThreshold, 0.5).empty());
}

TEST(DetectSticks, StuckThroughoutIsOneStick) {
  const auto t = Times(300, 0.1);
  std::vector<double> w(300, 0.0005);
  const auto sticks = DetectSticks(t, w, kThreshold, 11.08);
  ASSERT_EQ(sticks.size(), 1u);
  EXPECT_EQ(sticks[0].first, 0u);
  EXPECT_EQ(sticks[0].last, 299u);
}

TEST(DetectSticks, ThresholdIsStrictAndOnTheMagnitude) {
  const auto t = Times(40, 1.0);
  std::vector<double> w(40, kMoving);
  Stuck(w, 0, 9, -0.5 * kThreshold);    // backwards but slow: stuck
  Stuck(w, 15, 24, kThreshold);         // exactly at the threshold: not stuck
  Stuck(w, 30, 39, -2.0 * kThreshold);  // backwards and fast: not stuck
  const auto sticks = DetectSticks(t, w, kThreshold, 5.0);
  ASSERT_EQ(sticks.size(), 1u);
  EXPECT_EQ(sticks[0].first, 0u);
  EXPECT_EQ(sticks[0].last, 9u);
}

TEST(DetectSticks, SingleSamplesAboveTheThresholdSplitAStick) {
  // Creep noise below the threshold (fixed seed), with three spikes poking above it.
  const std::size_t n = 1000;
  const auto t = Times(n, 0.1);
  std::mt19937 rng(20200101);
  std::uniform_real_distribution<double> noise(-0.99 * kThreshold, 0.99 * kThreshold);
  std::vector<double> w(n);
  for (double& v : w) v = noise(rng);
  w[300] = 1.01 * kThreshold;
  w[301] = -1.5 * kThreshold;  // a two-sample spike, the second one backwards
  w[600] = 1.0001 * kThreshold;
  w[650] = kThreshold;  // at the threshold counts as moving
  const auto sticks = DetectSticks(t, w, kThreshold, 2.0);
  ASSERT_EQ(sticks.size(), 4u);
  EXPECT_EQ(sticks[0].first, 0u);
  EXPECT_EQ(sticks[0].last, 299u);
  EXPECT_EQ(sticks[1].first, 302u);
  EXPECT_EQ(sticks[1].last, 599u);
  EXPECT_EQ(sticks[2].first, 601u);
  EXPECT_EQ(sticks[2].last, 649u);
  EXPECT_EQ(sticks[3].first, 651u);
  EXPECT_EQ(sticks[3].last, n - 1);
}

TEST(DetectSticks, NoisyVelocityAroundTheThresholdMatchesARunByRunCount) {
  // Noise straddling the threshold: runs of stuck samples have random lengths. Every stick must
  // be a maximal stuck run of the required duration, and every such run a stick.
  const std::size_t n = 5000;
  const auto t = Times(n, 0.1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> w(n);
  for (double& v : w) v = kThreshold * (u(rng) < 0.93 ? 0.5 : 1.5);
  const double min_duration = 1.0;  // 11 samples
  const auto sticks = DetectSticks(t, w, kThreshold, min_duration);

  std::vector<int> in_stick(n, 0);
  for (const Stick& s : sticks) {
    EXPECT_GE(s.last - s.first, 10u);
    if (s.first > 0) {
      EXPECT_GE(w[s.first - 1], kThreshold);
    }
    if (s.last + 1 < n) {
      EXPECT_GE(w[s.last + 1], kThreshold);
    }
    for (std::size_t i = s.first; i <= s.last; ++i) {
      EXPECT_LT(w[i], kThreshold);
      in_stick[i] = 1;
    }
  }
  // Every stuck run of at least 11 samples is covered.
  std::size_t expected = 0;
  for (std::size_t i = 0; i < n;) {
    if (w[i] >= kThreshold) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && w[j + 1] < kThreshold) ++j;
    if (j - i >= 10) {
      ++expected;
      EXPECT_EQ(in_stick[i], 1) << "run at " << i;
    }
    i = j + 1;
  }
  EXPECT_EQ(sticks.size(), expected);
  EXPECT_GT(expected, 5u);  // the seed gives a meaningful number of both kinds of run
  EXPECT_LT(expected, 200u);
}

TEST(DetectSticks, BadInputThrows) {
  const auto t = Times(10, 1.0);
  std::vector<double> w(10, 0.0);
  EXPECT_THROW(DetectSticks(t, std::vector<double>(9, 0.0), kThreshold, 1.0), std::invalid_argument);
  std::vector<double> repeated = t;
  repeated[5] = repeated[4];
  EXPECT_THROW(DetectSticks(repeated, w, kThreshold, 1.0), std::invalid_argument);
  std::vector<double> backwards = t;
  backwards[5] = 3.0;
  EXPECT_THROW(DetectSticks(backwards, w, kThreshold, 1.0), std::invalid_argument);
  EXPECT_THROW(DetectSticks(t, w, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(DetectSticks(t, w, kThreshold, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ss
