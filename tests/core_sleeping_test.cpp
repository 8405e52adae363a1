// Box2D island sleeping (MethodDef::sleeping): a grain at rest falls asleep, and wakes when touched.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "core/simulation.h"

namespace ss {
namespace {

// A resting grain at r = 15.8 on the far side from the intruder, and a second one sliding at it
// on a base without dynamic friction (mu_d_pb 0: nothing slows it; mu_s_pb 1: v' stops the other).
struct TwoGrains {
  explicit TwoGrains(bool sleeping) : sim(Job(sleeping), {{0.0, -15.8, 0.5}, {-3.0, -15.8, 0.5}}) {}
  static JobDef Job(bool sleeping) {
    JobDef job;
    job.mu_d_pb = 0.0;
    job.mu_s_pb = 1.0;
    job.steps = 1;
    job.method.sleeping = sleeping;
    return job;
  }
  b2Body* resting() const { return sim.scene().grains[0]; }
  b2Body* sliding() const { return sim.scene().grains[1]; }
  void Run(double time) {
    for (int i = 0; i < static_cast<int>(time / 0.001); ++i) sim.Step();
  }
  Simulation sim;
};

TEST(Sleeping, RestingGrainFallsAsleepAndWakesWhenTouched) {
  TwoGrains scene(true);
  scene.Run(1.0);  // Box2D's b2_timeToSleep is 0.5 time units
  ASSERT_FALSE(scene.resting()->IsAwake());
  scene.sliding()->SetLinearVelocity(b2Vec2(1.0f, 0.0f));  // wakes it; reaches the other at t = 2
  scene.Run(1.5);
  ASSERT_FALSE(scene.resting()->IsAwake()) << "woken before the touch";
  scene.Run(1.5);
  EXPECT_TRUE(scene.resting()->IsAwake());
  EXPECT_GT(scene.resting()->GetPosition().x, 0.05f) << "the touched grain did not move";
}

TEST(Sleeping, OffKeepsEveryGrainAwake) {
  TwoGrains scene(false);
  scene.Run(2.0);
  EXPECT_TRUE(scene.resting()->IsAwake());
}

}  // namespace
}  // namespace ss
