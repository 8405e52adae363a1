// The force's rise in sticks against ramps whose slope and linearity are known (as the Python
// tests of stats/stick_rise.py had them, which this replaces).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/stick_rise.h"

namespace ss {
namespace {

constexpr double kK = 3591.98, kOmega = 0.00432, kR = 15.8;
constexpr double kStuckRate = kK * kOmega / kR;  // m g per time unit, a fully stuck intruder

std::vector<double> Times() {
  std::vector<double> t;
  for (int i = 0; i < 1000; ++i) t.push_back(0.1 * i);
  return t;
}

Stick Between(double begin, double end) { return Stick{0, 0, begin, end}; }

TEST(StickRises, AStuckIntruderLoadsTheSpringAtKOmegaOverR) {
  const std::vector<double> t = Times();
  std::vector<double> f;
  for (double x : t) f.push_back(40.0 + kStuckRate * x);
  const auto rises = StickRises(t, f, {Between(10.0, 30.0), Between(50.0, 90.0)}, kStuckRate);
  ASSERT_EQ(rises.size(), 2u);
  for (const StickRise& r : rises) {
    EXPECT_NEAR(r.ratio, 1.0, 1e-9);
    EXPECT_NEAR(r.r2, 1.0, 1e-12);
  }
}

TEST(StickRises, ACreepingIntruderLoadsItSlowerByItsCreepOverOmega) {
  const std::vector<double> t = Times();
  const double creep = 1.25e-4;
  std::vector<double> f;
  for (double x : t) f.push_back(kK * (kOmega - creep) * x / kR);
  const auto rises = StickRises(t, f, {Between(0.0, 99.0)}, kStuckRate);
  ASSERT_EQ(rises.size(), 1u);
  EXPECT_NEAR(rises[0].ratio, 1.0 - creep / kOmega, 1e-9);
}

TEST(StickRises, AStickOfFewerThanThreeSamplesIsLeftOutAndAWobbleLowersR2) {
  const std::vector<double> t = Times();
  std::vector<double> f;
  for (double x : t) f.push_back(kStuckRate * x + 5.0 * std::sin(x));
  const auto rises = StickRises(t, f, {Between(10.0, 10.15), Between(20.0, 60.0)}, kStuckRate);
  ASSERT_EQ(rises.size(), 1u);
  EXPECT_GT(rises[0].r2, 0.5);
  EXPECT_LT(rises[0].r2, 0.999);
}

TEST(StickRises, ASlackSpringHasNoR2) {
  const std::vector<double> t = Times();
  const std::vector<double> f(t.size(), 0.0);
  const auto rises = StickRises(t, f, {Between(10.0, 30.0)}, kStuckRate);
  ASSERT_EQ(rises.size(), 1u);
  EXPECT_EQ(rises[0].ratio, 0.0);
  EXPECT_TRUE(std::isnan(rises[0].r2));
}

}  // namespace
}  // namespace ss
