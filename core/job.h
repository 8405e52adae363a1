// What one run is: the physics point, the run length, and the method settings.
// Plain structs with the paper's values as defaults (like b2BodyDef).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/cell.h"

namespace ss {

// How the intruder is held on its circle of radius CellDef::intruder_orbit_radius.
enum class IntruderHold {
  kJoint,   // rigid b2DistanceJoint to a static anchor at the centre (the default)
  kSpring,  // explicit radial spring of stiffness MethodDef::radial_stiffness (the paper's wording)
};

// How the base's friction acts on the grains (core/basal_friction.h says what each does).
enum class BasalFrictionModel {
  kPaper,     // the paper's rule, applied before each step: mu_d force, or stop below v' = mu_s g dt
  kImplicit,  // a b2FrictionJoint per grain, solved with the contacts: Coulomb stick and slip
};

// Whether the intruder may turn about its own centre as contacts rub it.
enum class IntruderSpin {
  kFixed,  // no spin: in the experiment the intruder is a rod fixed to the pusher arm (the default)
  kFree,   // a free disk on its circle, as a Box2D body held at its centre would be
};

// What the paper's basal rule does to a grain it stops (|v| below v').
enum class StoppedGrainSpin {
  kKept,    // only the linear velocity is zeroed: the paper's words (the default)
  kZeroed,  // the angular velocity too, as the first author's public Box2D code does
};

// How a contact's friction coefficient comes from Table II.
enum class FrictionMixing {
  kPairs,     // each pair gets Table II's value exactly (fixture values chosen for it; the default)
  kFixtures,  // each fixture carries its row's value and Box2D mixes sqrt(fA fB), as the first
              // author's code sets friction: then grain-wall is 0.96 and grain-intruder 0.70
};

struct MethodDef {
  double dt = 0.001;  // time units
  // 5, not the paper's "typically 100": the method campaign (README, "Speed against accuracy")
  // found it within the noise floor of 100 in both regimes at a tenth of the cost.
  int velocity_iterations = 5;
  int position_iterations = 100;       // stops early once overlaps are within 3 b2_linearSlop
  double restitution_threshold = 0.0;  // d per time unit; Box2D's default 1.0 would switch e off
  bool sleeping = false;               // Box2D island sleeping
  bool continuous = false;             // Box2D continuous collision against the walls
  bool bullets = false;                // every grain a Box2D bullet: continuous against grains too
  IntruderHold intruder_hold = IntruderHold::kJoint;
  double radial_stiffness = 1.0e7;  // m g / d, for IntruderHold::kSpring
  IntruderSpin intruder_spin = IntruderSpin::kFixed;
  BasalFrictionModel basal_friction = BasalFrictionModel::kPaper;
  StoppedGrainSpin stopped_grain_spin = StoppedGrainSpin::kKept;  // BasalFrictionModel::kPaper only
  FrictionMixing friction_mixing = FrictionMixing::kPairs;
  int record_interval = 100;  // steps between recorded samples
  int snapshot_interval = 0;  // steps between grain snapshots; 0 = none
  // Steps between save points, where the world is rebuilt from its captured state, warm-start
  // impulses included, and may be saved to disk (core/run_state.h says why); 0 = none. 100 time
  // units at the default dt.
  std::int64_t save_interval = 100000;
};

// Stability monitors: a run that trips one stops and is stored as unstable.
struct MonitorDef {
  double max_overlap = 0.1;        // d
  double max_radius_error = 0.05;  // d, intruder off its circle
};

struct JobDef {
  double phi = 0.7724;
  double mu_d_pb = 0.36;
  double mu_s_pb = 1.0;
  std::uint64_t seed = 1;
  std::int64_t steps = 0;  // run length; a job file may give revolutions instead
  CellDef cell;
  GrainCounts counts;  // filled from phi by ResolveCounts unless given
  MethodDef method;
  MonitorDef monitor;
};

// Steps for a number of drive revolutions at time step dt (one revolution = 2 pi / omega).
std::int64_t StepsForRevolutions(double revolutions, double dt);

// Every problem with a job, each naming its field; empty when the job can run.
std::vector<std::string> ValidateJob(const JobDef& job);

const char* ToString(IntruderHold hold);
const char* ToString(IntruderSpin spin);
const char* ToString(BasalFrictionModel model);
const char* ToString(StoppedGrainSpin spin);
const char* ToString(FrictionMixing mixing);

}  // namespace ss
