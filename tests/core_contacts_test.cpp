// Table II's pair friction and restitution, read off the contacts Box2D actually builds.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include "core/simulation.h"
#include "core/units.h"

namespace ss {
namespace {

enum class Kind { kGrain, kWall, kIntruder };

Kind KindOf(const Scene& scene, const b2Body* body) {
  if (body == scene.walls) return Kind::kWall;
  if (body == scene.intruder) return Kind::kIntruder;
  return Kind::kGrain;
}

TEST(Contacts, CarryTableIIFrictionAndRestitution) {
  JobDef job;
  job.steps = 1;
  job.method.restitution_threshold = 0.02;
  const double r_wall = ApexRadius(job.cell.inner) + 0.5 - 0.002;  // touching the inner apex at angle 0
  const std::vector<GrainPlacement> grains = {
      {r_wall, 0.0, 0.5},                                     // grain on a wall triangle
      {15.8 - 0.625 - 0.5 + 0.002, 0.0, 0.5},                 // grain on the intruder
      {0.0, 15.8, 0.5}, {0.0, 15.8 + 1.0 - 0.002, 0.5},       // two grains touching
  };
  Simulation sim(job, grains);
  sim.Step();
  int seen[3] = {0, 0, 0};
  for (b2Contact* c = sim.scene().world->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const Kind a = KindOf(sim.scene(), c->GetFixtureA()->GetBody());
    const Kind b = KindOf(sim.scene(), c->GetFixtureB()->GetBody());
    const Kind other = a == Kind::kGrain ? b : a;
    const double expected = other == Kind::kWall ? kFrictionGrainWall
                            : other == Kind::kIntruder ? kFrictionGrainIntruder
                                                       : kFrictionGrainGrain;
    EXPECT_NEAR(c->GetFriction(), expected, 1e-6);
    EXPECT_NEAR(c->GetRestitution(), kRestitution, 1e-7);
    EXPECT_NEAR(c->GetRestitutionThreshold(), 0.02, 1e-7);
    ++seen[static_cast<int>(other)];
  }
  EXPECT_EQ(seen[0], 1) << "grain-grain contacts";
  EXPECT_EQ(seen[1], 1) << "grain-wall contacts";
  EXPECT_EQ(seen[2], 1) << "grain-intruder contacts";
}

}  // namespace
}  // namespace ss
