// How a run's recorded series is analysed: stick detection, the transient cut, the PDFs.
// Simulation units throughout: time sqrt(d/g), angles rad, angular velocity rad per time unit,
// force m g. Lab values are the paper's (Carlevaro et al. 2020), converted with d = 1.28 cm,
// g = 9.81 m/s^2, so one time unit is sqrt(0.0128 / 9.81) = 0.036122 s.
#pragma once

namespace ss {

struct AnalysisDef {
  // A sample is "stuck" when |omega_intruder| is below this. The paper's 0.04 rad/s
  // (0.04 * 0.036122 = 0.0014449).
  double omega_threshold = 0.001444;         // rad per time unit

  // Shortest stick, as time[last] - time[first] of a run of stuck samples. The paper's 0.4 s
  // converts to 0.4 / 0.036122 = 11.074, rounded to 11.08. At the default 0.1 sampling interval
  // every value in (11.0, 11.1] selects the same sticks (a run of 112 samples or more).
  double min_stick_duration = 11.08;         // time units

  // The first revolutions are transient (the paper drops one): samples with
  // theta_drive < skip_revolutions * 2 pi are removed before anything else is computed.
  double skip_revolutions = 1.0;             // drive revolutions, >= 0

  // Intruder angular velocity PDF. The drive runs at 0.00432; slips well above the range are
  // counted in Pdf::outside_fraction rather than silently dropped.
  // 0.04 is about 1.1 rad/s in the experiment's units, past the fastest slips in its Fig. 4.
  int velocity_bins = 210;
  double velocity_min = -0.002;              // rad per time unit
  double velocity_max = 0.040;               // rad per time unit

  // Spring force PDF. The spring only pulls, so the force is never negative.
  // 400 m g is 3.75 N with the experiment's calibration (m g = 9.37 mN), past its Fig. 5 range.
  int force_bins = 200;
  double force_min = 0.0;                    // m g
  double force_max = 400.0;                  // m g

  // The paper shows creep velocity and waiting time only for runs with at least this many
  // sticks; fewer sets RunStatistics::few_sticks (the values are still computed).
  int min_sticks_for_statistics = 20;
};

}  // namespace ss
