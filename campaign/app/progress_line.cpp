#include "campaign/app/progress_line.h"

#include <cmath>
#include <cstdio>

namespace ss {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

std::string ProgressLine(const RunProgress& p, double dt) {
  const double rate = p.wall_seconds > 0 ? p.step / p.wall_seconds : 0.0;
  const double left = rate > 0 ? (p.total_steps - p.step) / rate : NAN;
  char text[160];
  std::snprintf(text, sizeof text, "%5.1f%%  t = %.1f of %.1f  %.0f steps/s  %s left", 100.0 * p.step / p.total_steps,
                p.step * dt, p.total_steps * dt, rate, FormatDuration(left).c_str());
  return text;
}

std::string CampaignProgressLine(const CampaignProgress& p) {
  char text[160];
  std::snprintf(text, sizeof text, "progress [%s] done %zu  failed %zu  running %zu  pending %zu",
                FormatDuration(p.elapsed_seconds).c_str(), p.done, p.failed, p.running.size(), p.pending);
  std::string line = text;
  for (const auto& [id, f] : p.running) {
    std::snprintf(text, sizeof text, "  %.6s %3.0f%%", id.c_str(), 100.0 * f);
    line += text;
  }
  // At this session's speed: a resumed job's earlier part took no time here. Never less than the
  // slowest running job needs at its own speed.
  const double here = p.fraction_this_session;
  const double left = here > 0 ? p.elapsed_seconds * (1.0 - p.fraction_done) / here : NAN;
  return line + "  | left " + FormatDuration(std::fmax(left, p.slowest_job_seconds_left));  // NaN-aware
}

}  // namespace ss
