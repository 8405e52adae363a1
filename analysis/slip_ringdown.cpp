#include "analysis/slip_ringdown.h"

#include <cmath>

#include "analysis/statistics.h"

namespace ss {

std::vector<SlipRingdown> SlipRingdowns(const std::vector<double>& time, const std::vector<double>& kinetic_energy,
                                        const std::vector<double>& omega, double drive_omega,
                                        const std::vector<Stick>& sticks) {
  std::vector<SlipRingdown> rows;
  for (std::size_t k = 1; k < sticks.size(); ++k) {
    const double gap_start = sticks[k - 1].t_end, gap_end = sticks[k].t_begin;
    std::vector<std::size_t> inside;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (time[i] >= gap_start && time[i] < gap_end) inside.push_back(i);
    if (inside.size() < 2) continue;
    std::size_t peak = 0;
    for (std::size_t j = 1; j < inside.size(); ++j)
      if (kinetic_energy[inside[j]] > kinetic_energy[inside[peak]]) peak = j;
    const double top = kinetic_energy[inside[peak]];
    double end = gap_end;
    for (std::size_t j = peak; j < inside.size(); ++j) {
      if (kinetic_energy[inside[j]] < top / kRingdownDivisor) {
        end = time[inside[j]];
        break;
      }
    }
    std::size_t near = 0;
    for (std::size_t i : inside) near += std::fabs(omega[i] - drive_omega) < drive_omega * kNearDriveShare;
    rows.push_back({end - time[inside[peak]], gap_end - gap_start, top,
                    static_cast<double>(near) / static_cast<double>(inside.size())});
  }
  return rows;
}

RingdownSummary SummarizeRingdowns(const std::vector<SlipRingdown>& rows) {
  std::vector<double> ringdown, gap, peak;
  double weighted = 0.0, total = 0.0;
  for (const SlipRingdown& r : rows) {
    ringdown.push_back(r.ringdown);
    gap.push_back(r.gap);
    peak.push_back(r.peak_energy);
    weighted += r.near_drive * r.gap;
    total += r.gap;
  }
  RingdownSummary s;
  s.ringdown_q1 = Percentile(ringdown, 25.0);
  s.ringdown_median = Percentile(ringdown, 50.0);
  s.ringdown_q3 = Percentile(ringdown, 75.0);
  s.gap_q1 = Percentile(gap, 25.0);
  s.gap_median = Percentile(gap, 50.0);
  s.gap_q3 = Percentile(gap, 75.0);
  s.peak_energy_median = Percentile(peak, 50.0);
  s.near_drive = rows.empty() ? std::nan("") : weighted / total;
  return s;
}

}  // namespace ss
