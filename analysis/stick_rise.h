// The spring force during sticks, the paper's "increases approximately linearly with time"
// (Sec. III A). A stuck intruder loads the spring at K omega / r (torsion constant K, drive speed
// omega, orbit radius r); one creeping at omega_c, at K (omega - omega_c) / r. So the slope of the
// force in a stick over K omega / r is 1 for a stuck intruder, below 1 for a creeping one.
#pragma once

#include <vector>

#include "analysis/stick_detection.h"

namespace ss {

struct StickRise {
  double ratio = 0.0;  // least-squares slope of force against time, over stuck_rate
  double r2 = 0.0;     // the share of the force's variance about its mean the line explains;
                       // NaN for a constant force (a slack spring)
};

// One StickRise per stick holding at least 3 recorded samples with t_begin <= time <= t_end
// (the stick's times, so sticks found on camera frames select the recorded samples they span),
// in stick order; sticks with fewer are left out. stuck_rate = K omega / r, m g per time unit.
std::vector<StickRise> StickRises(const std::vector<double>& time, const std::vector<double>& force,
                                  const std::vector<Stick>& sticks, double stuck_rate);

}  // namespace ss
