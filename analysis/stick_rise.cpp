#include "analysis/stick_rise.h"

#include <cmath>
#include <limits>

namespace ss {

std::vector<StickRise> StickRises(const std::vector<double>& time, const std::vector<double>& force,
                                  const std::vector<Stick>& sticks, double stuck_rate) {
  std::vector<StickRise> rises;
  for (const Stick& s : sticks) {
    std::vector<double> t, f;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] >= s.t_begin && time[i] <= s.t_end) {
        t.push_back(time[i]);
        f.push_back(force[i]);
      }
    }
    if (t.size() < 3) continue;
    const double n = static_cast<double>(t.size());
    double tm = 0.0, fm = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      tm += t[i];
      fm += f[i];
    }
    tm /= n;
    fm /= n;
    // Centred sums: the times are ~1e4 and the stick ~10 long, so raw sums would lose digits.
    double stt = 0.0, stf = 0.0, spread = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      stt += (t[i] - tm) * (t[i] - tm);
      stf += (t[i] - tm) * (f[i] - fm);
      spread += (f[i] - fm) * (f[i] - fm);
    }
    const double slope = stf / stt, intercept = fm - slope * tm;
    double residual = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double e = f[i] - slope * t[i] - intercept;
      residual += e * e;
    }
    rises.push_back(
        {slope / stuck_rate, spread > 0.0 ? 1.0 - residual / spread : std::numeric_limits<double>::quiet_NaN()});
  }
  return rises;
}

}  // namespace ss
