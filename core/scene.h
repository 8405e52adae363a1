// The Box2D world of one run: walls, grains, the intruder and what holds it on its circle.
#pragma once

#include <memory>
#include <vector>

#include "core/body_state.h"
#include "core/job.h"
#include "core/packing.h"

// Named, not included: code that reaches a Scene through core/run.h does not compile against
// Box2D. Core's own files that use the bodies include <box2d/box2d.h>.
class b2Body;
class b2DistanceJoint;
class b2FrictionJoint;
class b2World;

namespace ss {

// Per-fixture friction. FrictionMixing::kPairs: chosen so that Box2D's mixing sqrt(fA fB) gives
// Table II's pair values; kFixtures: Table II's rows themselves, mixed by Box2D.
struct FixtureFriction {
  double grain, wall, intruder;
};
FixtureFriction FixtureFrictionForTableII(FrictionMixing mixing = FrictionMixing::kPairs);

// Every fixture's user data holds its index in creation order (walls' triangles, the intruder,
// then the grains), so a contact can be named by its two fixtures across a rebuilt world.
struct Scene {
  // Defined in scene.cpp, where b2World is complete.
  Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();

  std::unique_ptr<b2World> world;
  b2Body* walls = nullptr;   // one static body, every triangle a fixture
  b2Body* anchor = nullptr;  // fixture-less static body at the centre (joint hold, base)
  b2Body* intruder = nullptr;
  std::vector<b2Body*> grains;                 // in creation order: large grains first
  std::vector<double> grain_mass;              // m, per grain
  b2DistanceJoint* hold_joint = nullptr;       // IntruderHold::kJoint only
  std::vector<b2FrictionJoint*> basal_joints;  // BasalFrictionModel::kImplicit only, per grain
};

// The mutable state of one body (core/body_state.h).
BodyState CaptureBody(const b2Body* body);

// Builds the scene from every body's state (a world rebuilt from a save point).
Scene BuildScene(const JobDef& job, const BodyState& intruder, const std::vector<BodyState>& grains,
                 const std::vector<double>& grain_radius);

// Builds the scene in a fixed creation order: walls, anchor, intruder, then grains as placed.
// An empty `grains` is allowed: tests watch the intruder alone in the cell.
Scene BuildScene(const JobDef& job, const std::vector<GrainPlacement>& grains);

}  // namespace ss
