// Checks that a run is still physical. A run that fails one stops and is stored as unstable.
#pragma once

#include <string>

#include "core/job.h"
#include "core/simulation.h"

namespace ss {

// The monitors run at every recorded sample and, between samples, at least this often: with a
// large dt and the default record interval of 100 steps, a run would otherwise go unchecked for
// up to 100 time units.
constexpr double kMaxTimeBetweenChecks = 0.1;  // time units

// Steps between two monitor checks: the record interval, or less when dt is large.
std::int64_t CheckInterval(const MethodDef& method);

// Which monitor tripped, as stored beside the message (the run's reason_code).
enum class Instability {
  kNone,
  kNaN,      // NaN or infinity in the intruder's state or the grains' energy
  kRadius,   // the intruder off its circle by more than MonitorDef::max_radius_error
  kEscaped,  // a grain outside the channel
  kOverlap,  // an overlap above MonitorDef::max_overlap
};
const char* ToString(Instability what);  // "none", "nan", "radius", "escaped", "overlap"

struct StabilityVerdict {
  Instability what = Instability::kNone;
  std::string message;  // empty when all is well
};

StabilityVerdict CheckStability(const Simulation& sim, const Sample& sample);

}  // namespace ss
