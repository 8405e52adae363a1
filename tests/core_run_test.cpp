#include <gtest/gtest.h>

#include <cmath>

#include "core/run.h"
#include "core/stability_monitor.h"
#include "test_scenes.h"

namespace ss {
namespace {

TEST(Run, SameSeedBitIdenticalOtherSeedDifferent) {
  const JobDef job = test::SmallJob(0.75, 11, 3000);
  JobDef other = job;
  other.seed = 12;
  const RunOutput a = RunJob(job), b = RunJob(job), c = RunJob(other);
  ASSERT_EQ(a.status, RunStatus::kDone) << a.reason;
  ASSERT_EQ(a.series.size(), 31u);
  EXPECT_EQ(a.series.theta_intruder, b.series.theta_intruder);
  EXPECT_EQ(a.series.spring_force, b.series.spring_force);
  EXPECT_EQ(a.series.kinetic_energy, b.series.kinetic_energy);
  EXPECT_NE(a.series.kinetic_energy, c.series.kinetic_energy);
}

TEST(Run, RecordsEveryIntervalWithSteadyDrive) {
  JobDef job = test::SmallJob(0.7, 2, 1000);
  job.method.record_interval = 50;
  job.method.snapshot_interval = 500;
  const RunOutput out = RunJob(job);
  ASSERT_EQ(out.status, RunStatus::kDone) << out.reason;
  ASSERT_EQ(out.series.size(), 21u);
  for (std::size_t i = 0; i < out.series.size(); ++i) {
    EXPECT_EQ(out.series.step[i], static_cast<std::int64_t>(50 * i));
    EXPECT_DOUBLE_EQ(out.series.theta_drive[i], 0.00432 * 0.001 * 50 * i);
  }
  EXPECT_EQ(out.snapshots.step, (std::vector<std::int64_t>{0, 500, 1000}));
  ASSERT_EQ(out.snapshots.xy.size(), 3u);
  EXPECT_EQ(out.snapshots.xy[0].size(), 2 * out.snapshots.radius.size());
  EXPECT_EQ(static_cast<int>(out.snapshots.radius.size()), job.counts.total());
}

TEST(StabilityMonitor, RadialSpringPastItsLimitIsUnstable) {
  // sqrt(k/M) dt = 5 > 2: the explicit spring's integration blows up.
  JobDef job = test::SmallJob(0.7, 1, 2000);
  job.method.intruder_hold = IntruderHold::kSpring;
  job.method.radial_stiffness = 25.0 * 380.0 / (job.method.dt * job.method.dt);
  const RunOutput out = RunJob(job);
  EXPECT_EQ(out.status, RunStatus::kUnstable);
  EXPECT_NE(out.reason.find("off its circle"), std::string::npos) << out.reason;
  EXPECT_LT(out.steps_done, job.steps);
}

TEST(StabilityMonitor, TimeStepFarTooLargeIsUnstable) {
  // Hard contacts have no stiffness limit on dt, but at dt = 1 a step moves grains by more than
  // Box2D's position correction undoes: overlaps pass the monitor's 0.1 d within 1000 time units.
  // The default record interval (100 steps, here 100 time units) must not hide it: the monitors
  // also run between samples.
  JobDef job = test::SmallJob(0.75, 1, 1000);
  job.method.dt = 1.0;
  const RunOutput out = RunJob(job);
  EXPECT_EQ(out.status, RunStatus::kUnstable);
  EXPECT_NE(out.reason.find("overlap"), std::string::npos) << out.reason;
  EXPECT_NE(out.steps_done % job.method.record_interval, 0) << "caught only at a recorded sample";
}

TEST(StabilityMonitor, ChecksAtLeastEveryTenthOfATimeUnit) {
  MethodDef m;  // dt 0.001, a sample every 100 steps = 0.1 time units
  EXPECT_EQ(CheckInterval(m), 100);
  m.record_interval = 40;
  EXPECT_EQ(CheckInterval(m), 40);
  m.record_interval = 100;
  m.dt = 0.02;
  EXPECT_EQ(CheckInterval(m), 5);
  m.dt = 0.1;
  EXPECT_EQ(CheckInterval(m), 1);
  m.dt = 1.0;
  EXPECT_EQ(CheckInterval(m), 1);
}

TEST(StabilityMonitor, OverlapAboveTheLimitIsUnstable) {
  JobDef job = test::SmallJob(0.7, 1, 500);
  job.monitor.max_overlap = 1e-4;  // below Box2D's resting overlap of ~linear slop
  const RunOutput out = RunJob(job);
  EXPECT_EQ(out.status, RunStatus::kUnstable);
  EXPECT_NE(out.reason.find("overlap"), std::string::npos) << out.reason;
}

TEST(StabilityMonitor, DefaultsOnTheReferenceSceneAreStable) {
  // One short real run of the paper's reference point: phi 0.7724, mu_d_pb 0.36, mu_s_pb 1.0.
  JobDef job;
  job.steps = 1500;
  const RunOutput out = RunJob(ResolveCounts(job));
  ASSERT_EQ(out.status, RunStatus::kDone) << out.reason;
  EXPECT_EQ(out.series.size(), 16u);
  for (std::size_t i = 0; i < out.series.size(); ++i) {
    EXPECT_LT(out.series.max_overlap[i], 0.02);
    EXPECT_NEAR(out.series.intruder_radius[i], 15.8, 1e-3);
    EXPECT_GE(out.series.spring_force[i], 0.0);
  }
  EXPECT_GT(out.series.contacts.back(), 400);
  EXPECT_GT(out.series.spring_force.back(), 0.0);
}

}  // namespace
}  // namespace ss

namespace ss {
namespace {

// Save points: a run resumed from a captured state in a fresh RunLoop must go on bit for bit
// like the run that never stopped, at any save point it stops at.
TEST(SavePoint, ResumedRunIsBitIdenticalToTheUninterruptedOne) {
  JobDef job = test::SmallJob(0.75, 21, 3000);
  job.method.save_interval = 700;
  const RunOutput whole = RunJob(job);
  ASSERT_EQ(whole.status, RunStatus::kDone);
  for (int stop_at_save_point : {1, 2, 4}) {
    RunState state;
    {
      RunLoop first(job);
      int seen = 0;
      RunHooks hooks;
      hooks.save_point = [&](const RunLoop& loop) {
        if (++seen < stop_at_save_point) return false;
        state = loop.State();
        return true;
      };
      first.Advance(job.steps, hooks);
      ASSERT_FALSE(first.finished());
      EXPECT_EQ(state.world.step, 700 * stop_at_save_point);
    }
    RunLoop resumed(job, state);
    resumed.Advance(job.steps);
    const RunOutput out = resumed.TakeOutput();
    EXPECT_EQ(out.series.step, whole.series.step);
    EXPECT_EQ(out.series.theta_intruder, whole.series.theta_intruder) << "stopped at save point " << stop_at_save_point;
    EXPECT_EQ(out.series.kinetic_energy, whole.series.kinetic_energy);
    EXPECT_EQ(out.series.spring_force, whole.series.spring_force);
  }
}

// Found when save points dropped the warm-start impulses: a run with save points every 700 steps
// drifted from the one without. Now only the solver's contact order may change at a rebuild, so
// the two stay together (on this run, bit for bit); the spacing stays in the job's id because
// in general they may not.
TEST(SavePoint, KeepsTheRunOnItsPath) {
  JobDef job = test::SmallJob(0.75, 21, 3000);
  job.method.save_interval = 0;
  JobDef with_saves = job;
  with_saves.method.save_interval = 700;
  const Series a = RunJob(job).series, b = RunJob(with_saves).series;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a.spring_force[i], b.spring_force[i], 1e-6 * (1.0 + a.spring_force[i])) << "sample " << i;
    EXPECT_NEAR(a.kinetic_energy[i], b.kinetic_energy[i], 1e-6 * (1e-6 + a.kinetic_energy[i])) << "sample " << i;
  }
}
}  // namespace
}  // namespace ss
