// The ring-down after a slip against kinetic energies whose decay is known (as the Python tests
// of stats/slip_ringdown.py had them, which this replaces).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/slip_ringdown.h"

namespace ss {
namespace {

Stick Between(double begin, double end) { return Stick{0, 0, begin, end}; }

TEST(SlipRingdowns, AnExponentialDecayRingsDownInItsTimeConstantTimesLn10) {
  const double tau = 2.0;
  std::vector<double> t, energy, omega;
  for (int i = 0; i < 10000; ++i) {
    const double x = 0.01 * i;
    t.push_back(x);
    // Sticks [0, 10] and [60, 70]: the slip at 10 peaks at 20 and decays with time constant tau.
    energy.push_back(5.0 * (x < 20.0 ? std::max(0.0, x - 10.0) / 10.0 : std::exp(-(x - 20.0) / tau)));
    // At the drive speed for the gap's first 30 time units, then at twice it.
    omega.push_back(x < 40.0 ? 1.0 : 2.0);
  }
  const auto rows = SlipRingdowns(t, energy, omega, 1.0, {Between(0.0, 10.0), Between(60.0, 70.0)});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].ringdown, tau * std::log(10.0), 0.02);
  EXPECT_NEAR(rows[0].gap, 50.0, 1e-9);
  EXPECT_NEAR(rows[0].peak_energy, 5.0, 5e-3);
  EXPECT_NEAR(rows[0].near_drive, 30.0 / 50.0, 1e-3);
}

TEST(SlipRingdowns, EnergyThatNeverFallsToATenthRingsDownUntilTheNextStick) {
  std::vector<double> t, energy;
  for (int i = 0; i < 1000; ++i) {
    t.push_back(0.1 * i);
    energy.push_back(t.back() < 30.0 ? 1.0 : 0.5);
  }
  const std::vector<double> omega(t.size(), 0.0);
  // The peak is the gap's first sample; the second gap holds under 2 samples and is left out.
  const auto rows =
      SlipRingdowns(t, energy, omega, 1.0, {Between(0.0, 10.0), Between(40.0, 50.0), Between(50.05, 60.0)});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].ringdown, 30.0, 0.11);
  EXPECT_EQ(rows[0].near_drive, 0.0);
}

}  // namespace
}  // namespace ss
