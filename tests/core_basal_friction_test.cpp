// The paper's basal friction model against what it implies exactly.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation.h"
#include "core/units.h"

namespace ss {
namespace {

// A lone small disk far from walls and intruder, in the paper's cell.
JobDef LoneDiskJob(double mu_d, double mu_s) {
  JobDef job;
  job.mu_d_pb = mu_d;
  job.mu_s_pb = mu_s;
  job.steps = 1;
  return job;
}
const std::vector<GrainPlacement> kLoneDisk = {{0.0, 15.8, 0.5}};

double SlideDistance(double mu_d, double v0) {
  Simulation sim(LoneDiskJob(mu_d, 1.0), kLoneDisk);
  b2Body* disk = sim.scene().grains[0];
  disk->SetLinearVelocity(b2Vec2(static_cast<float>(v0), 0.0f));
  const b2Vec2 start = disk->GetPosition();
  for (int i = 0; i < 200000 && disk->GetLinearVelocity().LengthSquared() > 0.0f; ++i) sim.Step();
  EXPECT_EQ(disk->GetLinearVelocity().LengthSquared(), 0.0f) << "still sliding";
  return (disk->GetPosition() - start).Length();
}

TEST(BasalFriction, SlidingDiskStopsAfterVSquaredOverTwoMuG) {
  for (double mu_d : {0.36, 0.1, 0.05}) {
    for (double v0 : {0.2, 0.5}) {
      const double expected = v0 * v0 / (2.0 * mu_d * kGravity);
      EXPECT_NEAR(SlideDistance(mu_d, v0) / expected, 1.0, 0.01) << "mu_d " << mu_d << " v0 " << v0;
    }
  }
}

// Pushes the disk with a constant force for `time`; the displacement and the largest speed.
double PushedDisplacement(const JobDef& job, double force, double time, float* max_speed) {
  Simulation sim(job, kLoneDisk);
  b2Body* disk = sim.scene().grains[0];
  const b2Vec2 start = disk->GetPosition();
  *max_speed = 0.0f;
  const int steps = static_cast<int>(std::lround(time / job.method.dt));
  for (int i = 0; i < steps; ++i) {
    disk->ApplyForceToCenter(b2Vec2(static_cast<float>(force), 0.0f), true);
    sim.Step();
    *max_speed = std::max(*max_speed, disk->GetLinearVelocity().Length());
  }
  return (disk->GetPosition() - start).Length();
}

TEST(BasalFriction, DiskPushedBelowStaticThresholdStays) {
  const double mu_s = 1.0, mu_d = 0.36, time = 5.0, dt = 0.001;
  float max_speed;
  const double moved = PushedDisplacement(LoneDiskJob(mu_d, mu_s), 0.9 * mu_s * kGravity, time, &max_speed);
  // In the model a pushed grain is stopped at the start of every step, so it can only creep by
  // at most v' per unit time: v' = mu_s g dt, i.e. 0.005 d in 5 time units, versus ~4 d moving.
  EXPECT_LE(max_speed, mu_s * kGravity * dt * 1.0001);
  EXPECT_LT(moved, mu_s * kGravity * dt * time);
}

TEST(BasalFriction, DiskPushedAboveStaticThresholdAcceleratesAgainstDynamicFriction) {
  const double mu_s = 1.0, mu_d = 0.36, time = 5.0, force = 1.1;
  float max_speed;
  const double moved = PushedDisplacement(LoneDiskJob(mu_d, mu_s), force, time, &max_speed);
  const double expected = 0.5 * (force - mu_d * kGravity) * time * time;  // m = 1
  EXPECT_NEAR(moved / expected, 1.0, 0.01);
}

// The creep is exactly F dt / m: stopped before each step, the disk gains F dt / m in the step
// and moves F dt^2 / m (semi-implicit Euler). So the paper's model creeps in proportion to dt,
// the time step being part of the physics of a stick (the implicit model holds at zero).
TEST(BasalFriction, DiskPushedBelowStaticThresholdCreepsAtFDtOverM) {
  const double mu_s = 1.0, mu_d = 0.36, time = 5.0, force = 0.9;  // m = 1
  for (double dt : {0.001, 0.005, 0.01}) {
    JobDef job = LoneDiskJob(mu_d, mu_s);
    job.method.dt = dt;
    float max_speed;
    const double moved = PushedDisplacement(job, force, time, &max_speed);
    EXPECT_NEAR(moved / (force * dt * time), 1.0, 0.01) << "dt " << dt;
    EXPECT_NEAR(max_speed / (force * dt), 1.0, 0.01) << "dt " << dt;
  }
}

TEST(BasalFriction, FrictionlessBaseLetsTheDiskSlideForever) {
  Simulation sim(LoneDiskJob(0.0, 0.0), kLoneDisk);
  b2Body* disk = sim.scene().grains[0];
  disk->SetLinearVelocity(b2Vec2(0.1f, 0.0f));
  for (int i = 0; i < 1000; ++i) sim.Step();
  EXPECT_FLOAT_EQ(disk->GetLinearVelocity().x, 0.1f);
}

}  // namespace
}  // namespace ss

namespace ss {
namespace {

// The implicit model (a friction joint per grain, core/basal_friction.h) against Coulomb's law.
JobDef ImplicitLoneDiskJob(double mu_d, double mu_s, double dt) {
  JobDef job = LoneDiskJob(mu_d, mu_s);
  job.method.basal_friction = BasalFrictionModel::kImplicit;
  job.method.dt = dt;
  return job;
}

TEST(ImplicitBasalFriction, SlidingDiskStopsAfterVSquaredOverTwoMuG) {
  for (double dt : {0.001, 0.01}) {
    for (double mu_d : {0.36, 0.05}) {
      Simulation sim(ImplicitLoneDiskJob(mu_d, 1.0, dt), kLoneDisk);
      b2Body* disk = sim.scene().grains[0];
      const double v0 = 0.5;
      disk->SetLinearVelocity(b2Vec2(static_cast<float>(v0), 0.0f));
      const b2Vec2 start = disk->GetPosition();
      for (int i = 0; i < 100000 && disk->GetLinearVelocity().LengthSquared() > 0.0f; ++i) sim.Step();
      EXPECT_EQ(disk->GetLinearVelocity().LengthSquared(), 0.0f) << "still sliding";
      const double expected = v0 * v0 / (2.0 * mu_d * kGravity);
      EXPECT_NEAR((disk->GetPosition() - start).Length() / expected, 1.0, 0.01) << "dt " << dt << " mu_d " << mu_d;
    }
  }
}

TEST(ImplicitBasalFriction, DiskPushedBelowStaticThresholdHoldsWithoutCreep) {
  for (double dt : {0.001, 0.01}) {
    float max_speed;
    // Above mu_d m g, so a model without static friction would slide; below mu_s m g, so it holds.
    const double moved = PushedDisplacement(ImplicitLoneDiskJob(0.36, 1.0, dt), 0.9, 5.0, &max_speed);
    EXPECT_EQ(max_speed, 0.0f) << "dt " << dt;
    EXPECT_EQ(moved, 0.0) << "dt " << dt;
  }
}

TEST(ImplicitBasalFriction, DiskPushedAboveStaticThresholdAcceleratesAgainstDynamicFriction) {
  for (double dt : {0.001, 0.01}) {
    const double mu_s = 1.0, mu_d = 0.36, time = 5.0, force = 1.1;
    float max_speed;
    const double moved = PushedDisplacement(ImplicitLoneDiskJob(mu_d, mu_s, dt), force, time, &max_speed);
    const double expected = 0.5 * (force - mu_d * kGravity) * time * time;  // m = 1
    EXPECT_NEAR(moved / expected, 1.0, 0.01) << "dt " << dt;
  }
}

TEST(ImplicitBasalFriction, FrictionlessBaseLetsTheDiskSlideForever) {
  Simulation sim(ImplicitLoneDiskJob(0.0, 0.0, 0.001), kLoneDisk);
  b2Body* disk = sim.scene().grains[0];
  disk->SetLinearVelocity(b2Vec2(0.1f, 0.0f));
  for (int i = 0; i < 1000; ++i) sim.Step();
  EXPECT_FLOAT_EQ(disk->GetLinearVelocity().x, 0.1f);
}

TEST(ImplicitBasalFriction, ExertsNoTorque) {
  Simulation sim(ImplicitLoneDiskJob(0.36, 1.0, 0.001), kLoneDisk);
  b2Body* disk = sim.scene().grains[0];
  disk->SetLinearVelocity(b2Vec2(0.3f, 0.0f));
  disk->SetAngularVelocity(2.0f);
  for (int i = 0; i < 500; ++i) sim.Step();
  EXPECT_FLOAT_EQ(disk->GetAngularVelocity(), 2.0f) << "the paper has no rotational friction with the base";
  EXPECT_LT(disk->GetLinearVelocity().x, 0.3f);
}

}  // namespace
}  // namespace ss

namespace ss {
namespace {

// A spinning disk below v' is stopped; whether it keeps its spin is the job's choice.
float SpinAfterStop(StoppedGrainSpin rule) {
  JobDef job = LoneDiskJob(0.36, 1.0);
  job.method.stopped_grain_spin = rule;
  Simulation sim(job, kLoneDisk);
  b2Body* disk = sim.scene().grains[0];
  disk->SetLinearVelocity(b2Vec2(0.0005f, 0.0f));  // below v' = 0.001
  disk->SetAngularVelocity(0.3f);
  sim.Step();
  EXPECT_EQ(disk->GetLinearVelocity().LengthSquared(), 0.0f);
  return disk->GetAngularVelocity();
}

TEST(BasalFriction, StoppedGrainKeepsItsSpinUnlessZeroed) {
  EXPECT_FLOAT_EQ(SpinAfterStop(StoppedGrainSpin::kKept), 0.3f);  // no rotational friction
  EXPECT_EQ(SpinAfterStop(StoppedGrainSpin::kZeroed), 0.0f);
}

// A grain at rest that still spins is zeroed too (the rule acts on |v| <= v', 0 included), and a
// sliding grain keeps its spin under either rule.
TEST(BasalFriction, ZeroedSpinActsOnEveryStoppedGrainAndNoSlidingOne) {
  JobDef job = LoneDiskJob(0.36, 1.0);
  job.method.stopped_grain_spin = StoppedGrainSpin::kZeroed;
  const std::vector<GrainPlacement> two = {{0.0, 15.8, 0.5}, {0.0, -15.8, 0.5}};
  Simulation sim(job, two);
  b2Body* resting = sim.scene().grains[0];
  b2Body* sliding = sim.scene().grains[1];
  resting->SetAngularVelocity(0.2f);
  sliding->SetLinearVelocity(b2Vec2(0.5f, 0.0f));
  sliding->SetAngularVelocity(0.2f);
  sim.Step();
  EXPECT_EQ(resting->GetAngularVelocity(), 0.0f);
  EXPECT_FLOAT_EQ(sliding->GetAngularVelocity(), 0.2f);
}

}  // namespace
}  // namespace ss
