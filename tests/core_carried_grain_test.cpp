// How a lone grain leaves the intruder's front, against rigid-disk kinematics.
//
// A grain on the base feels no torque from it, so it rolls on the intruder instead of sliding,
// the contact carries no tangential force, and the grain moves along the contact normal n with
// the intruder's normal speed V.n (quasi-static: the basal friction stops it within 0.05 d).
// Its bearing alpha from the intruder's heading then grows as d(alpha)/ds = (sin alpha)/rho +
// 1/R over the intruder's path s (rho = 1.125 d between the centres; 1/R: the heading turns on
// the orbit, R = 15.8 d), until alpha = +-pi/2 ends the contact. So the grain is carried
//   s(alpha0) = rho * integral from alpha0 to +-pi/2 of d(alpha) / (sin alpha + rho / R),
// whatever the contact's friction or the intruder's spin. The model study measured carried grains
// (studies/model/REPORT.md, "What holds the intruder in the open channel").
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation.h"
#include "core/units.h"

namespace ss {
namespace {

constexpr double kOrbit = 15.8;
constexpr double kRho = 0.5 * kIntruderDiameter + 0.5 * kSmallDiameter;

// The kinematic carry: Simpson's rule from alpha0 to the side the grain leaves by.
double KinematicCarry(double alpha0) {
  const double end = alpha0 > -std::asin(kRho / kOrbit) ? kPi / 2 : -kPi / 2;
  const int n = 2000;
  const double h = (end - alpha0) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double a = alpha0 + i * h;
    sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) / (std::sin(a) + kRho / kOrbit);
  }
  return kRho * sum * h / 3.0;
}

// The intruder starts at rest at (R, 0) heading +y; the grain touches its front at bearing
// alpha0 (positive: the outer side). Returns the intruder's path at the last step they touch.
double SimulatedCarry(double alpha0, IntruderSpin spin, FrictionMixing mixing) {
  JobDef job;
  job.mu_d_pb = 0.36;
  job.mu_s_pb = 1.0;
  job.method.intruder_spin = spin;
  job.method.friction_mixing = mixing;
  const double gap = 1e-3;  // no overlap at the start
  const std::vector<GrainPlacement> grain = {
      {kOrbit + (kRho + gap) * std::sin(alpha0), (kRho + gap) * std::cos(alpha0), 0.5 * kSmallDiameter}};
  Simulation sim(job, grain);
  const b2Body* intruder = sim.scene().intruder;
  const b2Body* disk = sim.scene().grains[0];
  double last_touch = -1.0;
  for (int i = 0; i < 2000000; ++i) {
    sim.Step();
    const double distance = (disk->GetPosition() - intruder->GetPosition()).Length();
    if (distance < kRho + 1e-4) last_touch = sim.theta_intruder() * kOrbit;
    if (last_touch >= 0.0 && distance > kRho + 0.05) return last_touch;
  }
  ADD_FAILURE() << "the grain was still carried";
  return 0.0;
}

TEST(CarriedGrain, LeavesTheIntrudersFrontWhereRigidKinematicsSays) {
  for (double alpha0 : {0.1, 0.3, -0.3}) {
    const double expected = KinematicCarry(alpha0);
    // The grain-intruder friction 0.41 (Table II), or 0.70 (Box2D mixing the rows' values).
    for (FrictionMixing mixing : {FrictionMixing::kPairs, FrictionMixing::kFixtures}) {
      for (IntruderSpin spin : {IntruderSpin::kFixed, IntruderSpin::kFree}) {
        EXPECT_NEAR(SimulatedCarry(alpha0, spin, mixing) / expected, 1.0, 0.05)
            << "alpha0 " << alpha0 << ", " << ToString(spin) << ", " << ToString(mixing) << ", kinematic carry "
            << expected << " d";
      }
    }
  }
}

}  // namespace
}  // namespace ss
