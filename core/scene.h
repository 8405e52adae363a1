// The Box2D world of one run: walls, grains, the intruder and what holds it on its circle.
#pragma once

#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "core/job.h"
#include "core/packing.h"

namespace ss {

// Per-fixture friction chosen so that Box2D's mixing sqrt(fA fB) gives Table II's pair values.
struct FixtureFriction {
  double grain, wall, intruder;
};
FixtureFriction FixtureFrictionForTableII();

struct Scene {
  std::unique_ptr<b2World> world;
  b2Body* walls = nullptr;          // one static body, every triangle a fixture
  b2Body* anchor = nullptr;         // fixture-less static body at the centre (joint hold)
  b2Body* intruder = nullptr;
  std::vector<b2Body*> grains;      // in creation order: large grains first
  std::vector<double> grain_mass;   // m, per grain
};

// Builds the scene in a fixed creation order: walls, anchor, intruder, then grains as placed.
// An empty `grains` is allowed: tests watch the intruder alone in the cell.
Scene BuildScene(const JobDef& job, const std::vector<GrainPlacement>& grains);

}  // namespace ss
