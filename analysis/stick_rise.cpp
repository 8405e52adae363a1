#include "analysis/stick_rise.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace ss {

std::vector<StickRise> StickRises(const std::vector<double>& time, const std::vector<double>& force,
                                  const std::vector<double>& sticks, double stuck_rate) {
  if (time.size() != force.size()) throw std::invalid_argument("StickRises: time and force differ in length");
  if (sticks.size() % 2 != 0) throw std::invalid_argument("StickRises: sticks are not start, end pairs");
  std::vector<StickRise> rises;
  for (std::size_t k = 0; k + 1 < sticks.size(); k += 2) {
    const double start = sticks[k], end = sticks[k + 1];
    std::vector<double> t, f;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (time[i] >= start && time[i] <= end) {
        t.push_back(time[i]);
        f.push_back(force[i]);
      }
    if (t.size() < 3) continue;
    // The line through the means, with sums of deviations from them (as numpy's polyfit,
    // which centres and scales before it solves, to within rounding).
    double t_mean = 0.0, f_mean = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      t_mean += t[i];
      f_mean += f[i];
    }
    t_mean /= double(t.size());
    f_mean /= double(t.size());
    double stt = 0.0, stf = 0.0, spread = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      stt += (t[i] - t_mean) * (t[i] - t_mean);
      stf += (t[i] - t_mean) * (f[i] - f_mean);
      spread += (f[i] - f_mean) * (f[i] - f_mean);
    }
    const double slope = stf / stt, intercept = f_mean - slope * t_mean;
    double residual = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double r = f[i] - slope * t[i] - intercept;
      residual += r * r;
    }
    rises.push_back({slope / stuck_rate,
                     spread > 0.0 ? 1.0 - residual / spread : std::numeric_limits<double>::quiet_NaN()});
  }
  return rises;
}

}  // namespace ss
