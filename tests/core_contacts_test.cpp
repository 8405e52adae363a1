// Table II's pair friction and restitution, read off the contacts Box2D actually builds.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>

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

// The four contacts' friction under `mixing`: grain-wall, grain-intruder, grain-grain (checked).
void ExpectContactFriction(FrictionMixing mixing, double wall, double intruder, double grain) {
  JobDef job;
  job.steps = 1;
  job.method.friction_mixing = mixing;
  const std::vector<GrainPlacement> grains = {{ApexRadius(job.cell.inner) + 0.5 - 0.002, 0.0, 0.5},
                                              {15.8 - 0.625 - 0.5 + 0.002, 0.0, 0.5},
                                              {0.0, 15.8, 0.5},
                                              {0.0, 15.8 + 1.0 - 0.002, 0.5}};
  Simulation sim(job, grains);
  sim.Step();
  int touching = 0;
  for (b2Contact* c = sim.scene().world->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const Kind a = KindOf(sim.scene(), c->GetFixtureA()->GetBody());
    const Kind b = KindOf(sim.scene(), c->GetFixtureB()->GetBody());
    const Kind other = a == Kind::kGrain ? b : a;
    EXPECT_NEAR(c->GetFriction(), other == Kind::kWall ? wall : other == Kind::kIntruder ? intruder : grain, 1e-6);
    ++touching;
  }
  EXPECT_EQ(touching, 3);
}

// Table II's rows as fixture values, mixed by Box2D as sqrt(fA fB) (the first author's code).
TEST(Contacts, FixtureMixingGivesTheGeometricMeanOfTableIIRows) {
  ExpectContactFriction(FrictionMixing::kFixtures, std::sqrt(1.20 * 0.77), std::sqrt(1.20 * 0.41), 1.20);
  EXPECT_NEAR(std::sqrt(1.20 * 0.77), 0.961, 0.001);
  EXPECT_NEAR(std::sqrt(1.20 * 0.41), 0.701, 0.001);
  ExpectContactFriction(FrictionMixing::kPairs, 0.77, 0.41, 1.20);
}

TEST(Contacts, CarryTableIIFrictionAndRestitution) {
  JobDef job;
  job.steps = 1;
  job.method.restitution_threshold = 0.02;
  const double r_wall = ApexRadius(job.cell.inner) + 0.5 - 0.002;  // touching the inner apex at angle 0
  const std::vector<GrainPlacement> grains = {
      {r_wall, 0.0, 0.5},                      // grain on a wall triangle
      {15.8 - 0.625 - 0.5 + 0.002, 0.0, 0.5},  // grain on the intruder
      {0.0, 15.8, 0.5},
      {0.0, 15.8 + 1.0 - 0.002, 0.5},  // two grains touching
  };
  Simulation sim(job, grains);
  sim.Step();
  int seen[3] = {0, 0, 0};
  for (b2Contact* c = sim.scene().world->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const Kind a = KindOf(sim.scene(), c->GetFixtureA()->GetBody());
    const Kind b = KindOf(sim.scene(), c->GetFixtureB()->GetBody());
    const Kind other = a == Kind::kGrain ? b : a;
    const double expected = other == Kind::kWall       ? kFrictionGrainWall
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
