// The spring force during sticks, the paper's "increases approximately linearly with time".
// A stuck intruder loads the spring at K omega / r (torsion constant K, drive angular speed
// omega, orbit radius r); one creeping at omega_c during the stick, at K (omega - omega_c) / r.
#pragma once

#include <vector>

namespace ss {

struct StickRise {
  double slope_ratio = 0.0;  // least-squares slope of force against time, over stuck_rate
  double r_squared = 0.0;    // the share of the force's variance about its mean the line explains;
                             // NaN when the force is constant over the stick
};

// One StickRise per stick [start, end] (sticks: start, end pairs, sqrt(d/g)) that holds at least
// 3 samples with start <= time <= end; sticks with fewer are left out.
std::vector<StickRise> StickRises(const std::vector<double>& time, const std::vector<double>& force,
                                  const std::vector<double>& sticks, double stuck_rate);

}  // namespace ss
