// Checks that a run is still physical. A run that fails one stops and is stored as unstable.
#pragma once

#include <string>

#include "core/job.h"
#include "core/simulation.h"

namespace ss {

// Empty when all is well, else the reason: NaN, a grain outside the channel, an overlap above
// MonitorDef::max_overlap, or the intruder off its circle by more than max_radius_error.
std::string CheckStability(const Simulation& sim, const Sample& sample);

}  // namespace ss
