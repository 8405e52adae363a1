// Continuous collision for every grain (MethodDef::bullets): a grain that moves into another
// within one step ends that step deep inside it without, and at first contact with.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "core/simulation.h"

namespace ss {
namespace {

// Two grains 2.4 d apart at r = 15.8, far from the intruder; the first shot at the second at
// 2 d per step (dt 0.01, v 200, Box2D's largest step b2_maxTranslation), frictionless base.
// Their distance after one step: 0.4 d unchecked (0.6 d deep), about 1 d as a bullet (Box2D
// moves the pair to its time of impact and solves the contact in the rest of the step).
float DistanceAfterOneStep(bool bullets) {
  JobDef job;
  job.mu_d_pb = 0.0;
  job.mu_s_pb = 0.0;
  job.steps = 1;
  job.method.dt = 0.01;
  job.method.continuous = true;
  job.method.bullets = bullets;
  Simulation sim(job, {{-0.9, -15.8, 0.5}, {1.5, -15.8, 0.5}});
  sim.scene().grains[0]->SetLinearVelocity(b2Vec2(200.0f, 0.0f));
  sim.Step();
  return (sim.scene().grains[1]->GetPosition() - sim.scene().grains[0]->GetPosition()).Length();
}

TEST(Bullets, GrainShotIntoAnotherEndsTheStepInContactOnlyAsABullet) {
  EXPECT_NEAR(DistanceAfterOneStep(false), 0.4f, 1e-4f) << "without bullets the step is not cut at the contact";
  // Box2D's time of impact leaves them 3 b2_linearSlop (0.015 d) deep at most; e = 0.05 parts them.
  const float bullet = DistanceAfterOneStep(true);
  EXPECT_GE(bullet, 1.0f - 0.015f) << "a bullet's step ends in contact, not inside";
  EXPECT_LT(bullet, 1.1f);
}

TEST(Bullets, NeedContinuousCollision) {
  JobDef job;
  job.steps = 1;
  job.method.bullets = true;
  const std::vector<std::string> errors = ValidateJob(job);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("bullets: needs continuous true"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace ss
