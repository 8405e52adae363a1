// How a run's recorded series is analysed: stick detection, the transient cut, the PDFs.
// Simulation units throughout: time sqrt(d/g), angles rad, angular velocity rad per time unit,
// force m g. Lab values are the paper's (Carlevaro et al. 2020), converted with d = 1.28 cm,
// g = 9.81 m/s^2, so one time unit is sqrt(0.0128 / 9.81) = 0.036122 s.
#pragma once

namespace ss {

// The paper's camera frame interval, 0.02 s (Sec. II: "the cameras capture images every 0.02 s"):
// 0.02 / 0.036122 = 0.55368 time units. The value to give velocity_frame_interval to measure the
// velocity as the experiment did.
constexpr double kCameraFrameInterval = 0.55368;  // time units

struct AnalysisDef {
  // The velocity everything below that says omega uses: the stick detection, the creep velocity,
  // the stuck fraction and the velocity PDF. 0: the recorded instantaneous omega_intruder, one
  // value per recorded sample (the default, and how every archive before this setting was
  // analysed). T > 0: the experiment's camera velocity, the intruder's angle at frames every T
  // from the first kept sample, differenced between consecutive frames (CameraFrameVelocity in
  // analysis/camera_frames.h); kCameraFrameInterval is the paper's. T must span at least one
  // recorded interval. The force statistics stay on the recorded samples either way: the
  // experiment's force has its own clock (a load cell read every 0.01 s, finer than the frames).
  double velocity_frame_interval = 0.0;  // time units; 0 = recorded omega

  // A sample is "stuck" when |omega_intruder| is below this. The paper's 0.04 rad/s
  // (0.04 * 0.036122 = 0.0014449).
  double omega_threshold = 0.001444;  // rad per time unit

  // Shortest stick, as time[last] - time[first] of a run of stuck samples. The paper's 0.4 s
  // converts to 0.4 / 0.036122 = 11.074, rounded to 11.08. At the default 0.1 sampling interval
  // every value in (11.0, 11.1] selects the same sticks (a run of 112 samples or more).
  double min_stick_duration = 11.08;  // time units

  // The first revolutions are transient (the paper drops one): samples with
  // theta_drive < skip_revolutions * 2 pi are removed before anything else is computed.
  double skip_revolutions = 1.0;  // drive revolutions, >= 0

  // Intruder angular velocity PDF. The drive runs at 0.00432; slips well above the range are
  // counted in Pdf::outside_fraction rather than silently dropped.
  // 0.04 is about 1.1 rad/s in the experiment's units, past the fastest slips in its Fig. 4.
  // These bins are 0.0002 wide, a seventh of the stick threshold. The paper states neither its
  // bins nor the cameras' spatial resolution, so the experiment's velocity step (the tracking's
  // smallest angle over 0.02 s) cannot be derived from it. What the paper does state is the
  // scale below which its analysis calls a velocity rest, the threshold 0.04 rad/s, and that
  // "simulations provide a much higher resolution for velocities ... than those achieved in the
  // experiments" (Sec. V). So for comparing the PDF's maximum with its Fig. 4, bins about one
  // threshold wide are recommended, finer bins resolving the creep spike the experiment could
  // not: 30 bins on [-0.00216, 0.04104] are 0.00144 wide, a third of the drive speed (0.04
  // rad/s is 0.34 of the experiment's 0.119 rad/s drive), and put both zero and the drive speed
  // at the middle of a bin.
  int velocity_bins = 210;
  double velocity_min = -0.002;  // rad per time unit
  double velocity_max = 0.040;   // rad per time unit

  // Spring force PDF. The spring only pulls, so the force is never negative.
  // 400 m g is 3.75 N with the experiment's calibration (m g = 9.37 mN), past its Fig. 5 range.
  int force_bins = 200;
  double force_min = 0.0;    // m g
  double force_max = 400.0;  // m g

  // The paper shows creep velocity and waiting time only for runs with at least this many
  // sticks; fewer sets RunStatistics::few_sticks (the values are still computed).
  int min_sticks_for_statistics = 20;
};

}  // namespace ss
