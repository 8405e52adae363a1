// Everything a run needs to go on bit for bit from a save point: the bodies' float state in
// creation order, the solver's warm-start impulses, the step, the unwrapped intruder angle, and
// what was recorded so far.
//
// Save Point Notes
// Box2D's broad-phase tree, contact list order and contact caches cannot be restored through any
// public API, so a world restored from a file would not continue like the one that saved it. So at
// every save point the run rebuilds its world from the captured state, whether or not it stops
// there: a run resumed from a saved state and one that never stopped then take the same path, bit
// for bit (same binary, same creation order). The rebuild carries the warm-start impulses of every
// contact and joint (core/warm_start.h), so the force network of a jammed pack goes on; what
// changes is only the order in which the solver visits the contacts. Save points thus still shape
// the trajectory slightly, which is why their spacing, MethodDef::save_interval, is part of a
// job's identity.
#pragma once

#include <cstdint>
#include <vector>

#include "core/body_state.h"
#include "core/series.h"
#include "core/warm_start_state.h"

namespace ss {

struct WorldState {
  std::int64_t step = 0;
  double theta_intruder = 0.0;  // rad, unwrapped
  BodyState intruder;
  std::vector<BodyState> grains;
  std::vector<double> grain_radius;      // d
  std::vector<ContactImpulse> contacts;  // touching contacts' warm-start impulses
  std::vector<float> joint_impulses;     // CaptureJointImpulses, in the scene's joint order
};

struct RunState {
  WorldState world;
  Series series;
  Snapshots snapshots;
  double wall_seconds = 0.0;  // spent before this state, for the record
};

}  // namespace ss
