// What a save point keeps of Box2D's solver, as plain data: the warm-start impulses of the
// touching contacts, and how many floats the joints carry. No Box2D here, so the code that saves
// and checks a run's state (campaign's checkpoints) does not compile against it; capturing and
// restoring them from a world is core/warm_start.h.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ss {

struct MethodDef;

// The impulses of one touching contact. Every contact here has one manifold point (circle-circle
// and polygon-circle), but two are kept as Box2D allows.
struct ContactImpulse {
  std::uint32_t fixture_a = 0, fixture_b = 0;  // creation indices of the two fixtures
  std::int32_t points = 0;
  std::uint32_t id[2] = {0, 0};  // b2ContactID::key of each manifold point
  float normal[2] = {0, 0}, tangent[2] = {0, 0};
};

// The floats of CaptureJointImpulses (core/warm_start.h) for a job's method and grain count,
// before any scene is built (a checkpoint's check).
std::size_t JointStateSize(const MethodDef& method, std::size_t grains);
// Whether two methods build the same joints (the intruder's hold, the implicit friction's), so
// that impulses saved under one fit the other. Where they do not, the joints start from zero.
bool SameJoints(const MethodDef& a, const MethodDef& b);

}  // namespace ss
