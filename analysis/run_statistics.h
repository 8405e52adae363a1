// The analysis of one run: the paper's per-run quantities from its recorded series.
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/analysis_settings.h"
#include "analysis/histogram.h"
#include "analysis/slip_ringdown.h"
#include "analysis/stick_detection.h"
#include "analysis/stick_release.h"
#include "analysis/stick_rise.h"

namespace ss {

// Everything is computed on the kept samples only: those from the first sample with
// theta_drive >= def.skip_revolutions * 2 pi to the end (the transient cut; theta_drive must be
// non-decreasing, so this drops exactly the samples below the cut). The velocity is the kept
// omega, or with def.velocity_frame_interval T > 0 the camera velocity of the kept theta_intruder
// (CameraFrameVelocity: frames every T from the first kept sample); "velocity samples" below are
// the one or the other. Definitions:
// - analysed_time = time[last kept] - time[first kept], the span of the kept samples.
// - sticks: DetectSticks on the velocity samples; a stick in progress at the cut starts at the
//   first one. Indices refer to the full input series (with frames: to the frame velocities,
//   0 being the first).
// - stuck_fraction = sum of stick durations / the span of the velocity samples, measured like a
//   stick's duration (time[last] - time[first]), so a run stuck throughout is one stick and
//   stuck_fraction is exactly 1. With the recorded omega that span is analysed_time; with frames
//   it is a whole number of frame intervals, one to two intervals short of analysed_time.
// - mean_force, force_p10, force_p90: of spring_force over the kept (recorded) samples; force_se
//   is the block-averaging standard error of mean_force (BlockAverage; see statistics.h), and
//   force_se_converged says whether the run was long enough for it to be reliable.
// - creep_velocity: mean over sticks of each stick's mean velocity (samples first..last inclusive).
// - waiting_time: mean over consecutive sticks of next.t_begin - this.t_end.
// - creep_velocity_se, waiting_time_se: their standard errors from the spread over the sticks
//   (over the waits), taken as independent events: the error bar of a point with one seed, and
//   what decides how many sticks a verdict needs. NaN with fewer than 2 sticks (waits).
// - velocity_pdf: NormalizedHistogram of the velocity samples; force_pdf: of the kept force;
//   def's bins.
// With fewer than 2 kept samples nothing can be measured: n_sticks = 0, the statistics are NaN,
// analysed_time = 0, the PDFs have their edges, zero density and NaN outside_fraction (if
// nothing was kept) or the one sample's histogram. With frames and fewer than 2 velocity samples
// (the kept span shorter than 2 T) there are no sticks and stuck_fraction is NaN.
struct RunStatistics {
  int n_sticks = 0;
  double mean_force = 0.0;  // m g
  double force_se = 0.0;    // m g
  bool force_se_converged = false;
  double force_p10 = 0.0;          // m g
  double force_p90 = 0.0;          // m g
  double creep_velocity = 0.0;     // rad per time unit; NaN when there are no sticks
  double waiting_time = 0.0;       // time units; NaN with fewer than 2 sticks
  double creep_velocity_se = 0.0;  // rad per time unit
  double waiting_time_se = 0.0;    // time units
  double stuck_fraction = 0.0;     // 1
  bool few_sticks = true;          // n_sticks < def.min_sticks_for_statistics
  double analysed_time = 0.0;      // time units
  std::size_t analysed_samples = 0;
  std::vector<Stick> sticks;  // indices relative to the full input series
  Pdf velocity_pdf;           // density per (rad per time unit)
  Pdf force_pdf;              // density per m g
  // What the run's events show beyond the above, from series AnalyzeRun does not read (the
  // kinetic energy, the steps) and the run's own cell and save interval: filled by the code that
  // reads a stored run (campaign/store, AnalyzeSeries). stick_rises_stored is false for a run
  // whose stored analysis predates the rises (then they are empty, which is not "no rise").
  bool stick_rises_stored = true;
  std::vector<StickRise> stick_rises;        // StickRises over `sticks`
  std::vector<SlipRingdown> slip_ringdowns;  // SlipRingdowns over `sticks`
  std::vector<StickRelease> releases;        // ReleasesFromSavePoints
};

// Throws std::invalid_argument naming the first bad field of def: bins > 0, min < max (finite),
// omega_threshold > 0, min_stick_duration > 0, skip_revolutions >= 0,
// min_sticks_for_statistics >= 0, velocity_frame_interval finite and >= 0.
void ValidateAnalysisDef(const AnalysisDef& def);

// Throws std::invalid_argument, before computing anything, for a bad def, series of different
// lengths, time not strictly increasing, theta_drive decreasing somewhere, or frames shorter than
// the longest recorded interval (FramesSpanRecordedInterval; the message names
// velocity_frame_interval). theta_intruder is read only with frames.
RunStatistics AnalyzeRun(const std::vector<double>& time, const std::vector<double>& theta_drive,
                         const std::vector<double>& theta_intruder, const std::vector<double>& omega,
                         const std::vector<double>& force, const AnalysisDef& def);

}  // namespace ss
