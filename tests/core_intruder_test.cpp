// The intruder alone in an empty cell: on its circle, dragged by a spring that only pulls.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/run.h"
#include "core/simulation.h"
#include "core/torsion_spring.h"
#include "core/units.h"
#include "test_scenes.h"

namespace ss {
namespace {

TEST(TorsionSpring, OnlyPulls) {
  EXPECT_DOUBLE_EQ(SpringTorque(kSpringConstant, 0.1, 0.05), kSpringConstant * 0.05);
  EXPECT_EQ(SpringTorque(kSpringConstant, 0.05, 0.1), 0.0);
  EXPECT_EQ(SpringTorque(kSpringConstant, 0.1, 0.1), 0.0);
}

TEST(TorsionSpring, DriveAngleComesFromTheStepCount) {
  EXPECT_DOUBLE_EQ(DriveAngle(kDriveOmega, 0.001, 1454441), kDriveOmega * 0.001 * 1454441);
  EXPECT_EQ(StepsForRevolutions(1.0, 0.001), 1454441);
}

// Exactly known: from rest, the loaded spring swings the intruder as an undamped oscillator,
// lag(t) = (omega / omega_n) sin(omega_n t). At t = pi / omega_n the lag is back to zero with the
// intruder at twice the drive speed; the spring goes slack (it cannot push back) and the intruder
// coasts ahead at 2 omega for good.
void ExpectFollowsDriveOnCircle(IntruderHold hold, double max_radius_error) {
  JobDef job;
  job.method.intruder_hold = hold;
  job.steps = 40000;
  Simulation sim(job, std::vector<GrainPlacement>{});
  const double omega_n = std::sqrt(kSpringConstant / (kIntruderMass * 15.8 * 15.8));
  double worst_radius_error = 0.0, max_lag = 0.0, release_time = -1.0;
  while (sim.step() < job.steps) {
    sim.Step();
    const Sample s = sim.Measure();
    worst_radius_error = std::max(worst_radius_error, std::abs(s.intruder_radius - 15.8));
    max_lag = std::max(max_lag, s.theta_drive - s.theta_intruder);
    ASSERT_GE(s.spring_force, 0.0);
    if (s.theta_intruder >= s.theta_drive) {
      ASSERT_EQ(s.spring_force, 0.0) << "the spring pushed at t = " << s.time;
      if (release_time < 0.0) release_time = s.time;
    }
  }
  EXPECT_LT(worst_radius_error, max_radius_error);
  EXPECT_NEAR(max_lag / (kDriveOmega / omega_n), 1.0, 0.01);
  EXPECT_NEAR(release_time / (kPi / omega_n), 1.0, 0.01);
  EXPECT_NEAR(sim.Measure().omega_intruder / (2.0 * kDriveOmega), 1.0, 0.01);
}

TEST(Intruder, RigidJointKeepsItOnItsCircleAndItFollowsTheDrive) {
  ExpectFollowsDriveOnCircle(IntruderHold::kJoint, 1e-4);
}

TEST(Intruder, StiffRadialSpringKeepsItNearItsCircle) { ExpectFollowsDriveOnCircle(IntruderHold::kSpring, 1e-3); }

}  // namespace
}  // namespace ss

namespace ss {
namespace {

// intruder_spin: by default the intruder keeps its orientation; a free one is turned by the
// grains rubbing past it.
double LargestIntruderSpin(IntruderSpin spin) {
  JobDef job = test::SmallJob(0.75, 1, 3000);
  job.method.intruder_spin = spin;
  Simulation sim(job);
  double largest = 0.0;
  while (sim.step() < job.steps) {
    sim.Step();
    largest = std::max(largest, std::abs(double(sim.scene().intruder->GetAngularVelocity())));
  }
  return largest;
}

TEST(Intruder, SpinsOnlyWhenFree) {
  EXPECT_EQ(LargestIntruderSpin(IntruderSpin::kFixed), 0.0);
  EXPECT_GT(LargestIntruderSpin(IntruderSpin::kFree), 1e-4);
}

}  // namespace
}  // namespace ss
