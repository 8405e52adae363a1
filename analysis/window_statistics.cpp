#include "analysis/window_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/run_statistics.h"

namespace ss {

namespace {

constexpr double kTwoPi = 6.283185307179586;

std::vector<double> Slice(const std::vector<double>& x, std::size_t begin, std::size_t end) {
  return {x.begin() + static_cast<std::ptrdiff_t>(begin), x.begin() + static_cast<std::ptrdiff_t>(end)};
}

double ModeOf(const Pdf& pdf) {
  if (pdf.density.empty()) return std::nan("");
  const auto fullest = std::max_element(pdf.density.begin(), pdf.density.end()) - pdf.density.begin();
  return 0.5 * (pdf.edges[fullest] + pdf.edges[fullest + 1]);
}

}  // namespace

std::vector<WindowStatistics> StatisticsByWindow(const std::vector<double>& time,
                                                 const std::vector<double>& theta_drive,
                                                 const std::vector<double>& theta_intruder,
                                                 const std::vector<double>& omega, const std::vector<double>& force,
                                                 double drive_omega, const AnalysisDef& def, double window_revolutions,
                                                 double first_revolution) {
  if (!(window_revolutions > 0.0) || !std::isfinite(window_revolutions))
    throw std::invalid_argument("window: must be > 0 drive revolutions");
  if (!(first_revolution >= 0.0) || !std::isfinite(first_revolution))
    throw std::invalid_argument("from: must be >= 0 drive revolutions");
  if (!(drive_omega > 0.0) || !std::isfinite(drive_omega))
    throw std::invalid_argument("drive_omega: must be > 0 rad per time unit");
  AnalysisDef alone = def;
  alone.skip_revolutions = 0.0;
  std::vector<WindowStatistics> windows;
  const double width = window_revolutions * kTwoPi, start = first_revolution * kTwoPi;
  std::size_t begin = 0;
  while (begin < time.size() && theta_drive[begin] < start) ++begin;
  for (int k = 0; begin < time.size(); ++k) {
    std::size_t end = begin;
    while (end < time.size() && theta_drive[end] < start + (k + 1) * width) ++end;
    if (end == begin) continue;  // an empty window (none with the paper's sampling)
    const RunStatistics s =
        AnalyzeRun(Slice(time, begin, end), Slice(theta_drive, begin, end), Slice(theta_intruder, begin, end),
                   Slice(omega, begin, end), Slice(force, begin, end), alone);
    WindowStatistics w;
    w.revolution_begin = first_revolution + k * window_revolutions;
    w.revolution_end = end < time.size() ? w.revolution_begin + window_revolutions : theta_drive[end - 1] / kTwoPi;
    w.samples = end - begin;
    w.n_sticks = s.n_sticks;
    w.stuck_fraction = s.stuck_fraction;
    w.velocity_mode = ModeOf(s.velocity_pdf);
    w.mean_force = s.mean_force;
    w.creep_velocity = s.creep_velocity;
    std::size_t slack = 0;
    for (const Stick& stick : s.sticks)  // by time: with camera frames a stick's indices are frames'
      for (std::size_t i = begin; i < end; ++i)
        slack += time[i] >= stick.t_begin && time[i] <= stick.t_end && force[i] <= 0.0;
    w.slack_stuck_fraction = static_cast<double>(slack) / static_cast<double>(end - begin);
    std::size_t below = 0, near_drive = 0;
    for (std::size_t i = begin; i < end; ++i) {
      below += std::fabs(omega[i]) < def.omega_threshold;
      near_drive += std::fabs(omega[i] - drive_omega) < 0.5 * drive_omega;
    }
    w.below_threshold_fraction = static_cast<double>(below) / static_cast<double>(end - begin);
    w.near_drive_fraction = static_cast<double>(near_drive) / static_cast<double>(end - begin);
    windows.push_back(w);
    begin = end;
  }
  return windows;
}

}  // namespace ss
