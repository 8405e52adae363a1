#include "analysis/run_statistics.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "analysis/camera_frames.h"
#include "analysis/statistics.h"

namespace ss {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 6.28318530717958647692;

void Require(bool ok, const char* field, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("AnalysisDef::") + field + " " + rule);
  }
}

std::vector<double> Tail(const std::vector<double>& x, std::size_t begin) {
  return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(begin), x.end());
}

}  // namespace

void ValidateAnalysisDef(const AnalysisDef& def) {
  Require(def.omega_threshold > 0.0 && std::isfinite(def.omega_threshold), "omega_threshold", "must be finite and > 0");
  Require(def.min_stick_duration > 0.0 && std::isfinite(def.min_stick_duration), "min_stick_duration",
          "must be finite and > 0");
  Require(def.skip_revolutions >= 0.0 && std::isfinite(def.skip_revolutions), "skip_revolutions",
          "must be finite and >= 0");
  Require(def.velocity_bins > 0, "velocity_bins", "must be > 0");
  Require(std::isfinite(def.velocity_min), "velocity_min", "must be finite");
  Require(std::isfinite(def.velocity_max) && def.velocity_min < def.velocity_max, "velocity_max",
          "must be finite and > velocity_min");
  Require(def.force_bins > 0, "force_bins", "must be > 0");
  Require(std::isfinite(def.force_min), "force_min", "must be finite");
  Require(std::isfinite(def.force_max) && def.force_min < def.force_max, "force_max", "must be finite and > force_min");
  Require(def.min_sticks_for_statistics >= 0, "min_sticks_for_statistics", "must be >= 0");
  Require(def.velocity_frame_interval >= 0.0 && std::isfinite(def.velocity_frame_interval), "velocity_frame_interval",
          "must be finite and >= 0 (0: the recorded omega)");
}

RunStatistics AnalyzeRun(const std::vector<double>& time, const std::vector<double>& theta_drive,
                         const std::vector<double>& theta_intruder, const std::vector<double>& omega,
                         const std::vector<double>& force, const AnalysisDef& def) {
  ValidateAnalysisDef(def);
  const std::size_t n = time.size();
  if (theta_drive.size() != n || theta_intruder.size() != n || omega.size() != n || force.size() != n) {
    throw std::invalid_argument("AnalyzeRun: time, theta_drive, theta_intruder, omega and force differ in length");
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(time[i] > time[i - 1])) {
      throw std::invalid_argument("AnalyzeRun: time must be strictly increasing");
    }
    if (!(theta_drive[i] >= theta_drive[i - 1])) {
      throw std::invalid_argument("AnalyzeRun: theta_drive must be non-decreasing");
    }
  }
  const bool frames = def.velocity_frame_interval > 0.0;
  if (frames && !FramesSpanRecordedInterval(def.velocity_frame_interval, LongestRecordedInterval(time))) {
    std::ostringstream what;
    what << "AnalysisDef::velocity_frame_interval must be at least the longest recorded interval, "
         << LongestRecordedInterval(time) << ", not " << def.velocity_frame_interval;
    throw std::invalid_argument(what.str());
  }

  // The transient cut.
  const double cut = def.skip_revolutions * kTwoPi;
  std::size_t begin = 0;
  while (begin < n && theta_drive[begin] < cut) ++begin;

  const std::vector<double> t = Tail(time, begin);
  const std::vector<double> f = Tail(force, begin);
  // The velocity samples, and where their indices start in the input series.
  const VelocitySeries v = frames ? CameraFrameVelocity(t, Tail(theta_intruder, begin), def.velocity_frame_interval)
                                  : VelocitySeries{t, Tail(omega, begin)};
  const std::size_t index_offset = frames ? 0 : begin;

  RunStatistics r;
  r.analysed_samples = t.size();
  r.velocity_pdf = NormalizedHistogram(v.omega, def.velocity_bins, def.velocity_min, def.velocity_max);
  r.force_pdf = NormalizedHistogram(f, def.force_bins, def.force_min, def.force_max);

  if (t.size() < 2) {
    r.mean_force = r.force_se = r.force_p10 = r.force_p90 = kNaN;
    r.creep_velocity = r.waiting_time = r.stuck_fraction = kNaN;
    r.creep_velocity_se = r.waiting_time_se = kNaN;
    r.analysed_time = 0.0;
    r.few_sticks = 0 < def.min_sticks_for_statistics;
    return r;
  }

  r.analysed_time = t.back() - t.front();
  r.mean_force = Mean(f);
  const BlockingResult blocking = BlockAverage(f);
  r.force_se = blocking.se;
  r.force_se_converged = blocking.converged;
  r.force_p10 = Percentile(f, 10.0);
  r.force_p90 = Percentile(f, 90.0);

  const std::vector<Stick> local = DetectSticks(v.time, v.omega, def.omega_threshold, def.min_stick_duration);
  double stuck_time = 0.0;
  std::vector<double> creeps, waits;  // one per stick, one per pair of consecutive sticks
  for (const Stick& s : local) {
    stuck_time += s.Duration();
    double sum = 0.0;
    for (std::size_t i = s.first; i <= s.last; ++i) sum += v.omega[i];
    creeps.push_back(sum / static_cast<double>(s.last - s.first + 1));
    r.sticks.push_back(Stick{s.first + index_offset, s.last + index_offset, s.t_begin, s.t_end});
  }
  for (std::size_t k = 1; k < local.size(); ++k) waits.push_back(local[k].t_begin - local[k - 1].t_end);
  // NaN means (no sticks, fewer than 2) and standard errors (fewer than 2 values) come with it.
  const AggregateValue creep = Aggregate(creeps), wait = Aggregate(waits);

  r.n_sticks = static_cast<int>(local.size());
  r.creep_velocity = creep.mean;
  r.creep_velocity_se = creep.se;
  r.waiting_time = wait.mean;
  r.waiting_time_se = wait.se;
  // With the recorded omega v.time is t, and this is stuck_time / analysed_time.
  const double velocity_span = v.time.size() < 2 ? 0.0 : v.time.back() - v.time.front();
  r.stuck_fraction = velocity_span > 0.0 ? stuck_time / velocity_span : kNaN;
  r.few_sticks = r.n_sticks < def.min_sticks_for_statistics;
  return r;
}

}  // namespace ss
