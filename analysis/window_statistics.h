// A run's statistics window by window of drive revolutions: whether and when a steady state
// sets in (the paper drops only the first revolution and runs 2 to 10).
#pragma once

#include <vector>

#include "analysis/analysis_settings.h"

namespace ss {

// Each window holds the samples with s + k w <= theta_drive / 2 pi < s + (k + 1) w, for w =
// window_revolutions and s = first_revolution (earlier samples are left out), analysed alone (AnalyzeRun, no transient cut): a stick that crosses a
// window's edge counts in each window for its part there, if that part is long enough. With
// def.velocity_frame_interval > 0 each window's camera frames start at its first sample.
struct WindowStatistics {
  double revolution_begin = 0.0, revolution_end = 0.0;  // drive revolutions
  std::size_t samples = 0;
  int n_sticks = 0;
  double stuck_fraction = 0.0;  // 1
  double velocity_mode = 0.0;   // rad per time unit: the velocity PDF's fullest bin's centre
  double mean_force = 0.0;      // m g
  double creep_velocity = 0.0;  // rad per time unit; NaN without sticks
  // The share of the window's samples that lie in a stick while the spring is slack (zero force):
  // the intruder ran ahead of the drive in a slip and waits for it, held by nothing but the grains
  // it stopped against. A part of stuck_fraction (as a share of samples, not of time).
  double slack_stuck_fraction = 0.0;
  // The share of the window's samples with |omega| < def.omega_threshold. Unlike stuck_fraction it
  // counts every such sample, in a stick of min_stick_duration or not, as a share of samples (not
  // of time), and reads the recorded omega even with camera frames: at or a little above
  // stuck_fraction where the intruder rests briefly between slips.
  double below_threshold_fraction = 0.0;
  // The share of the window's samples with |omega - drive_omega| < drive_omega / 2 (recorded
  // omega): the intruder moving with the drive, the flow that stuck_fraction cannot tell from a
  // slip; a window neither stuck nor near the drive is in slips (or creep above the threshold).
  double near_drive_fraction = 0.0;
};

// Windows from first_revolution up to the last sample; a last window shorter than w is kept and
// says so by its revolution_end. Throws std::invalid_argument for window_revolutions <= 0,
// first_revolution < 0, drive_omega <= 0 (rad per time unit) or what AnalyzeRun refuses.
std::vector<WindowStatistics> StatisticsByWindow(const std::vector<double>& time,
                                                 const std::vector<double>& theta_drive,
                                                 const std::vector<double>& theta_intruder,
                                                 const std::vector<double>& omega, const std::vector<double>& force,
                                                 double drive_omega, const AnalysisDef& def, double window_revolutions,
                                                 double first_revolution = 0.0);

}  // namespace ss
