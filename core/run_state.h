// Everything a run needs to go on bit for bit from a save point: the bodies' float state in
// creation order, the step, the unwrapped intruder angle, and what was recorded so far.
//
// Save Point Notes
// Box2D keeps warm-start impulses and contact caches that no public API can save. So at every
// save point the run rebuilds its world from the captured state, whether or not it stops there:
// a run resumed from a saved state and one that never stopped then take the same path, bit for
// bit (same binary, same creation order). Save points shape the trajectory, which is why their
// spacing, MethodDef::save_interval, is part of a job's identity.
#pragma once

#include <cstdint>
#include <vector>

#include "core/scene.h"
#include "core/series.h"

namespace ss {

struct WorldState {
  std::int64_t step = 0;
  double theta_intruder = 0.0;  // rad, unwrapped
  BodyState intruder;
  std::vector<BodyState> grains;
  std::vector<double> grain_radius;  // d
};

struct RunState {
  WorldState world;
  Series series;
  Snapshots snapshots;
  double wall_seconds = 0.0;  // spent before this state, for the record
};

}  // namespace ss
