// One run's world and the work of one time step: basal friction, the torsion spring, the
// intruder's hold on its circle, and b2World::Step.
#pragma once

#include <cstdint>
#include <memory>

#include "core/basal_friction.h"
#include "core/job.h"
#include "core/run_state.h"
#include "core/scene.h"

namespace ss {

class ContactImpulseRestorer;  // core/warm_start.h, a Box2D contact listener

// The observables of one recorded sample (see core/series.h for units).
struct Sample {
  std::int64_t step;
  double time, theta_drive, theta_intruder, omega_intruder, spring_force;
  double max_overlap;
  std::int32_t contacts;
  double kinetic_energy, intruder_radius;
};

class Simulation {
 public:
  // Packs the grains from job.seed and builds the world. job.counts must be resolved.
  explicit Simulation(const JobDef& job);
  // A given placement instead of a random packing (tests: a lone disk, an empty cell).
  Simulation(const JobDef& job, const std::vector<GrainPlacement>& grains);
  // A world rebuilt from a save point.
  Simulation(const JobDef& job, const WorldState& state);

  // Defined in simulation.cpp, where ContactImpulseRestorer is complete.
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  WorldState Capture() const;

  void Step();
  Sample Measure() const;  // walks the contacts: call at the record interval, not every step

  std::int64_t step() const { return step_; }
  double theta_intruder() const { return theta_intruder_; }
  double theta_drive() const;
  double spring_torque() const;
  const Scene& scene() const { return scene_; }
  Scene& scene() { return scene_; }
  const JobDef& job() const { return job_; }

 private:
  void ApplyDrive();
  void UpdateIntruderAngle();

  JobDef job_;
  Scene scene_;
  BasalFriction basal_;
  // Set only until the first step of a world rebuilt from a save point.
  std::unique_ptr<ContactImpulseRestorer> restorer_;
  std::int64_t step_ = 0;
  double theta_intruder_ = 0.0;  // unwrapped
};

}  // namespace ss
