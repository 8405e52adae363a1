// What Box2D's solver carries from one step to the next, so a world rebuilt at a save point goes
// on from the force network the old world had instead of re-solving it from zero.
//
// Warm Start Notes
// Box2D starts every step's velocity iterations from the impulses of the step before: each
// contact point's accumulated normal and tangent impulse (in its manifold) and each joint's
// accumulated impulse. At 5 velocity iterations a jammed, loaded pack cannot rebuild its force
// network from zero in one step, so a world rebuilt without them lurches: grains and the
// intruder jump at every save point. Three things carry them across:
// - contacts: captured from the touching contacts of the old world, keyed by their two fixtures
//   (each fixture's user data holds its index in creation order) and their manifold points'
//   feature ids; written into each new contact's manifold in b2ContactListener::PreSolve, which
//   Box2D calls after it computed the manifold and before the solver reads it;
// - joints: their accumulated impulses, read and written through the members Box2D declares
//   protected (warm_start.cpp says how);
// - the time-step ratio: Box2D scales every warm-start impulse by dt / dt_previous, which a new
//   world takes as 0 (it has no previous step). One step of an empty world, before any body
//   exists, gives it the previous dt with public calls only.
// The contact order of the new world still differs from the old one's, so the rebuilt run is a
// slightly different (equally valid) Gauss-Seidel sweep; run_state.h says why both paths rebuild.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/warm_start_state.h"

namespace ss {

struct Scene;

std::vector<ContactImpulse> CaptureContactImpulses(const b2World& world);

// What the scene's joints carry between steps, in the scene's joint order: the hold's distance
// joint (3 impulses), then each grain's basal friction joint (2 + 1 impulses and its limit).
std::vector<float> CaptureJointImpulses(const Scene& scene);
std::size_t JointStateSize(const Scene& scene);  // warm_start_state.h: the same from a method
void RestoreJointImpulses(const Scene& scene, const std::vector<float>& impulses);

// Gives a world without bodies the previous time step dt, so that its first step warm-starts
// at full strength (dtRatio 1) as the world it replaces would have.
void PrimeTimeStep(b2World& world, float dt);

// Writes captured impulses into the matching new contacts during the first step of a rebuilt
// world; remove it from the world after that step (it only looks things up).
class ContactImpulseRestorer : public b2ContactListener {
 public:
  explicit ContactImpulseRestorer(std::vector<ContactImpulse> contacts);
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
  // What the world will hold after its first step; a rebuilt world has no contacts before it.
  const std::vector<ContactImpulse>& contacts() const { return contacts_; }

 private:
  std::vector<ContactImpulse> contacts_;
  std::unordered_map<std::uint64_t, const ContactImpulse*> by_pair_;
};

}  // namespace ss
