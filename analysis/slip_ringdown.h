// How fast the grains come to rest after a slip: the paper's reading of its transition near
// mu_d_pb 0.1 ("particle motion is damped strongly enough" above it; below it "particles do not
// quickly come to rest after a slip event", Sec. IV B).
#pragma once

#include <vector>

#include "analysis/stick_detection.h"

namespace ss {

// The ring-down ends where the grains' kinetic energy first falls below its peak over this.
constexpr double kRingdownDivisor = 10.0;  // 1
// A gap sample is "near the drive speed" within this share of it: the paper's intermittent flow.
constexpr double kNearDriveShare = 0.5;  // 1

// One gap between consecutive sticks: the slip and what follows it.
struct SlipRingdown {
  double ringdown = 0.0;     // time units, from the energy's peak until it first falls below
                             // its peak / kRingdownDivisor; until the next stick if it never does
  double gap = 0.0;          // time units, next.t_begin - this.t_end
  double peak_energy = 0.0;  // m g d, the grains' kinetic energy at its peak in the gap
  double near_drive = 0.0;   // 1, share of the gap's samples with |omega - drive| < drive / 2
};

// A gap's samples are those with this.t_end <= time < next.t_begin; a gap holding fewer than 2 is
// left out. The peak is the first sample of the largest energy. Gaps in stick order.
std::vector<SlipRingdown> SlipRingdowns(const std::vector<double>& time, const std::vector<double>& kinetic_energy,
                                        const std::vector<double>& omega, double drive_omega,
                                        const std::vector<Stick>& sticks);

// A run's gaps in a few numbers (the ring-down table of the paper_reduced study): quartiles of
// the ring-down and of the gap (numpy's linear percentiles), the median peak energy, and the
// share of all gap samples near the drive speed (each gap's share weighted by its length). NaN
// without gaps.
struct RingdownSummary {
  double ringdown_q1 = 0.0, ringdown_median = 0.0, ringdown_q3 = 0.0;  // time units
  double gap_q1 = 0.0, gap_median = 0.0, gap_q3 = 0.0;                 // time units
  double peak_energy_median = 0.0;                                     // m g d
  double near_drive = 0.0;                                             // 1
};
RingdownSummary SummarizeRingdowns(const std::vector<SlipRingdown>& rows);

}  // namespace ss
