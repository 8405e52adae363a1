// A save point rebuilds the world (core/run_state.h). The rebuild must keep what the solver
// carries between steps, or a jammed pack at few velocity iterations lurches at every save point:
// found when the world was rebuilt without its contact and joint impulses every 100 time units.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/simulation.h"
#include "test_scenes.h"

namespace ss {
namespace {

struct Jump {
  double grain_velocity;  // largest difference of a grain's velocity from the uninterrupted run
  double intruder_omega;  // difference of the intruder's angular velocity
  double spring_force;    // difference of the spring's pull
};

Jump Difference(const Simulation& a, const Simulation& b) {
  Jump jump{0.0, std::abs(a.Measure().omega_intruder - b.Measure().omega_intruder),
            std::abs(a.Measure().spring_force - b.Measure().spring_force)};
  for (std::size_t i = 0; i < a.scene().grains.size(); ++i) {
    const b2Vec2 dv = a.scene().grains[i]->GetLinearVelocity() - b.scene().grains[i]->GetLinearVelocity();
    jump.grain_velocity = std::max(jump.grain_velocity, double(dv.Length()));
  }
  return jump;
}

class WarmStart : public ::testing::TestWithParam<BasalFrictionModel> {};

TEST_P(WarmStart, JammedLoadedPackCrossesASavePointWithoutAJump) {
  JobDef job = test::SmallJob(0.75, 1, 1);
  job.method.velocity_iterations = 5;  // the default: a cold start cannot rebuild the network in a step
  job.method.position_iterations = 100;
  job.method.basal_friction = GetParam();
  // The small cell jams for good: within 60-100 time units the spring pulls ~100 m g on a stuck
  // intruder. Go on to the first sample where it is stuck and loaded.
  Simulation run(job);
  const auto stuck_and_loaded = [&] {
    const Sample s = run.Measure();
    return s.spring_force > 50.0 && std::abs(s.omega_intruder) < 1e-4;
  };
  while (run.step() < 150000 && !(run.step() % 100 == 0 && stuck_and_loaded())) run.Step();
  const Sample loaded = run.Measure();
  ASSERT_GT(loaded.spring_force, 50.0);
  ASSERT_LT(std::abs(loaded.omega_intruder), 1e-4) << "the intruder should be stuck";

  const WorldState state = run.Capture();
  WorldState without_impulses = state;
  without_impulses.contacts.clear();
  without_impulses.joint_impulses.clear();
  Simulation rebuilt(job, state), cold(job, without_impulses);
  for (int i = 0; i < 20; ++i) {
    run.Step();
    rebuilt.Step();
    cold.Step();
  }
  const Jump warm_jump = Difference(rebuilt, run), cold_jump = Difference(cold, run);
  // What a rebuild that drops the impulses does, so the check below has teeth.
  EXPECT_GT(cold_jump.grain_velocity, 1e-4);
  EXPECT_GT(cold_jump.intruder_omega, 1e-5);
  // Carried across, the pack goes on as if nothing happened.
  EXPECT_LT(warm_jump.grain_velocity, 1e-3 * cold_jump.grain_velocity);
  EXPECT_LT(warm_jump.intruder_omega, 1e-3 * cold_jump.intruder_omega);
  EXPECT_LT(warm_jump.spring_force, 1e-6 * loaded.spring_force);
}

INSTANTIATE_TEST_SUITE_P(BothBasalFrictionModels, WarmStart,
                         ::testing::Values(BasalFrictionModel::kPaper, BasalFrictionModel::kImplicit),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(WarmStartState, CapturesEveryTouchingContactAndEveryJoint) {
  JobDef job = test::SmallJob(0.75, 1, 1);
  job.method.basal_friction = BasalFrictionModel::kImplicit;
  Simulation run(job);
  for (int i = 0; i < 2000; ++i) run.Step();
  const WorldState state = run.Capture();
  EXPECT_EQ(static_cast<int>(state.contacts.size()), run.Measure().contacts);
  EXPECT_EQ(state.joint_impulses.size(), 3 + 4 * run.scene().grains.size());
  double total_normal = 0.0;
  for (const ContactImpulse& c : state.contacts) {
    EXPECT_EQ(c.points, 1) << "circles and triangles touch at one point";
    EXPECT_NE(c.fixture_a, c.fixture_b);
    total_normal += c.normal[0];
  }
  EXPECT_GT(total_normal, 0.0);
}

}  // namespace
}  // namespace ss
