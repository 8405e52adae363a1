// One run's statistics on constructed series: transient cut, creep velocity, waiting time,
// stuck fraction, force statistics, and the degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/histogram.h"
#include "analysis/run_statistics.h"
#include "analysis/stick_detection.h"

namespace ss {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kMoving = 0.00432;

struct Series {
  std::vector<double> time, theta, intruder, omega, force;  // theta: the drive's; intruder: its angle
};

// Samples every dt; theta_drive = drive * t; intruder moving at kMoving; force ramp.
Series Make(std::size_t n, double dt, double drive) {
  Series s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    s.time.push_back(t);
    s.theta.push_back(drive * t);
    s.intruder.push_back(kMoving * t);
    s.omega.push_back(kMoving);
    s.force.push_back(static_cast<double>(i));
  }
  return s;
}

RunStatistics Analyze(const Series& s, const AnalysisDef& def) {
  return AnalyzeRun(s.time, s.theta, s.intruder, s.omega, s.force, def);
}

// No transient cut, sticks of at least 5 time units.
AnalysisDef Plain() {
  AnalysisDef def;
  def.skip_revolutions = 0.0;
  def.min_stick_duration = 5.0;
  // Explicit bins, so the tests do not move when the defaults do.
  def.velocity_bins = 120, def.velocity_min = -0.002, def.velocity_max = 0.022;
  def.force_bins = 100, def.force_min = 0.0, def.force_max = 100.0;
  return def;
}

void Stuck(Series& s, std::size_t first, std::size_t last, double omega) {
  for (std::size_t i = first; i <= last; ++i) s.omega[i] = omega;
}

TEST(AnalyzeRun, ClosedFormsOnConstructedSticks) {
  // dt = 0.5, 200 samples, t in [0, 99.5]. Three sticks with constant creep speeds.
  Series s = Make(200, 0.5, 0.0);
  Stuck(s, 10, 29, 0.0001);    // 19 intervals: 9.5
  Stuck(s, 60, 79, 0.0003);    // 9.5
  Stuck(s, 150, 190, 0.0008);  // 40 intervals: 20.0
  Stuck(s, 100, 105, 0.0);     // 2.5: too short, not a stick
  const AnalysisDef def = Plain();
  const RunStatistics r = Analyze(s, def);

  ASSERT_EQ(r.n_sticks, 3);
  ASSERT_EQ(r.sticks.size(), 3u);
  EXPECT_EQ(r.sticks[2].first, 150u);
  EXPECT_EQ(r.sticks[2].last, 190u);
  EXPECT_EQ(r.analysed_samples, 200u);
  EXPECT_DOUBLE_EQ(r.analysed_time, 99.5);
  EXPECT_DOUBLE_EQ(r.creep_velocity, (0.0001 + 0.0003 + 0.0008) / 3.0);
  // Gaps: t[60] - t[29] = 15.5, t[150] - t[79] = 35.5.
  EXPECT_DOUBLE_EQ(r.waiting_time, (15.5 + 35.5) / 2.0);
  // Standard errors over the sticks and the waits: sqrt(sum of squared deviations / (n - 1) / n).
  EXPECT_NEAR(r.creep_velocity_se, std::sqrt((9e-8 + 1e-8 + 16e-8) / 2.0 / 3.0), 1e-15);
  EXPECT_NEAR(r.waiting_time_se, 10.0, 1e-12);  // waits 25.5 -+ 10
  EXPECT_DOUBLE_EQ(r.stuck_fraction, (9.5 + 9.5 + 20.0) / 99.5);
  // force_i = i: mean 99.5, and numpy's linear percentiles of 0..199 are 19.9 and 179.1.
  EXPECT_DOUBLE_EQ(r.mean_force, 99.5);
  EXPECT_NEAR(r.force_p10, 19.9, 1e-12);
  EXPECT_NEAR(r.force_p90, 179.1, 1e-12);
  EXPECT_GT(r.force_se, 0.0);
  EXPECT_TRUE(r.few_sticks);  // 3 < 20
}

TEST(AnalyzeRun, CreepIsTheMeanOfPerStickMeansNotOfAllStuckSamples) {
  Series s = Make(100, 1.0, 0.0);
  Stuck(s, 0, 9, 0.0);       // 10 samples at 0
  Stuck(s, 50, 89, 0.0010);  // 40 samples at 0.001
  const RunStatistics r = Analyze(s, Plain());
  ASSERT_EQ(r.n_sticks, 2);
  EXPECT_DOUBLE_EQ(r.creep_velocity, 0.0005);  // the pooled sample mean would be 0.0008
  EXPECT_DOUBLE_EQ(r.waiting_time, 41.0);
}

TEST(AnalyzeRun, StuckThroughoutGivesExactlyOne) {
  Series s = Make(1000, 0.1, 0.0);
  Stuck(s, 0, 999, 0.0002);
  const RunStatistics r = Analyze(s, Plain());
  ASSERT_EQ(r.n_sticks, 1);
  EXPECT_EQ(r.stuck_fraction, 1.0);
  EXPECT_NEAR(r.creep_velocity, 0.0002, 1e-15);
  EXPECT_TRUE(std::isnan(r.waiting_time));
  EXPECT_TRUE(std::isnan(r.creep_velocity_se));  // one stick: no spread to measure
  EXPECT_TRUE(std::isnan(r.waiting_time_se));
}

TEST(AnalyzeRun, NoSticks) {
  const Series s = Make(1000, 0.1, 0.0);
  const RunStatistics r = Analyze(s, Plain());
  EXPECT_EQ(r.n_sticks, 0);
  EXPECT_TRUE(r.sticks.empty());
  EXPECT_TRUE(std::isnan(r.creep_velocity));
  EXPECT_TRUE(std::isnan(r.waiting_time));
  EXPECT_TRUE(std::isnan(r.creep_velocity_se));
  EXPECT_TRUE(std::isnan(r.waiting_time_se));
  EXPECT_EQ(r.stuck_fraction, 0.0);
  EXPECT_TRUE(r.few_sticks);
}

TEST(AnalyzeRun, TransientCutDropsExactlyTheFirstRevolution) {
  // The paper's drive and sampling: 2 revolutions at omega = 0.00432, dt = 0.1. Drive angle
  // 0.000432 i reaches 2 pi first at i = ceil(2 pi / 0.000432) = 14545.
  const double drive = 0.00432;
  const std::size_t n = 29200;
  Series s = Make(n, 0.1, drive);
  const std::size_t first_kept = 14545;
  ASSERT_LT(s.theta[first_kept - 1], kTwoPi);
  ASSERT_GE(s.theta[first_kept], kTwoPi);
  for (std::size_t i = 0; i < n; ++i) s.force[i] = i < first_kept ? 1000.0 : 2.0;
  Stuck(s, 1000, 1500, 0.0);                          // inside the transient: ignored
  Stuck(s, first_kept - 200, first_kept + 199, 0.0);  // straddles the cut: kept part, 19.9
  Stuck(s, 20000, 20300, 0.0);                        // after: 30.0

  const RunStatistics r = AnalyzeRun(s.time, s.theta, s.intruder, s.omega, s.force, AnalysisDef{});
  EXPECT_EQ(r.analysed_samples, n - first_kept);
  EXPECT_DOUBLE_EQ(r.analysed_time, s.time[n - 1] - s.time[first_kept]);
  EXPECT_EQ(r.mean_force, 2.0);  // no trace of the transient's 1000
  EXPECT_EQ(r.force_p90, 2.0);
  ASSERT_EQ(r.n_sticks, 2);
  EXPECT_EQ(r.sticks[0].first, first_kept);  // indices into the full series
  EXPECT_EQ(r.sticks[0].last, first_kept + 199);
  EXPECT_EQ(r.sticks[0].t_begin, s.time[first_kept]);
  EXPECT_EQ(r.sticks[1].first, 20000u);
  EXPECT_EQ(r.sticks[1].last, 20300u);
  EXPECT_DOUBLE_EQ(r.waiting_time, s.time[20000] - s.time[first_kept + 199]);
  // Only the kept samples are in the PDFs: every kept omega is 0 or the drive, both in range.
  EXPECT_EQ(r.velocity_pdf.outside_fraction, 0.0);
  EXPECT_EQ(r.force_pdf.outside_fraction, 0.0);

  // Two revolutions skipped leaves nothing to analyse; it must not crash.
  AnalysisDef two = Plain();
  two.skip_revolutions = 2.0;
  const Series shorter = Make(29000, 0.1, drive);  // ends just before 4 pi
  const RunStatistics none =
      AnalyzeRun(shorter.time, shorter.theta, shorter.intruder, shorter.omega, shorter.force, two);
  EXPECT_EQ(none.analysed_samples, 0u);
  EXPECT_EQ(none.n_sticks, 0);
  EXPECT_TRUE(std::isnan(none.mean_force));
  EXPECT_TRUE(std::isnan(none.force_se));
  EXPECT_TRUE(std::isnan(none.stuck_fraction));
  EXPECT_TRUE(std::isnan(none.creep_velocity));
  EXPECT_EQ(none.analysed_time, 0.0);
  EXPECT_EQ(none.force_pdf.edges.size(), 101u);
}

TEST(AnalyzeRun, FewerThanTwoSamplesGivesNaNNotACrash) {
  for (std::size_t n : {0u, 1u}) {
    const Series s = Make(n, 0.1, 0.0);
    const RunStatistics r = Analyze(s, Plain());
    EXPECT_EQ(r.analysed_samples, n);
    EXPECT_EQ(r.n_sticks, 0);
    EXPECT_TRUE(std::isnan(r.mean_force));
    EXPECT_TRUE(std::isnan(r.force_p10));
    EXPECT_TRUE(std::isnan(r.waiting_time));
    EXPECT_TRUE(r.few_sticks);
  }
}

TEST(AnalyzeRun, FewSticksFlagFollowsTheSetting) {
  Series s = Make(100, 1.0, 0.0);
  Stuck(s, 0, 9, 0.0);
  Stuck(s, 20, 29, 0.0);
  Stuck(s, 40, 49, 0.0);
  AnalysisDef def = Plain();
  def.min_sticks_for_statistics = 3;
  EXPECT_FALSE(Analyze(s, def).few_sticks);
  def.min_sticks_for_statistics = 4;
  EXPECT_TRUE(Analyze(s, def).few_sticks);
}

TEST(AnalyzeRun, PdfsIntegrateToOneOverTheKeptSamples) {
  Series s = Make(500, 0.1, 0.0);
  for (std::size_t i = 0; i < 500; ++i) {
    s.omega[i] = -0.004 + 0.03 * static_cast<double>(i) / 499.0;  // partly out of range
    s.force[i] = 0.3 * static_cast<double>(i);                    // 0..149.7, partly above 100
  }
  const RunStatistics r = Analyze(s, Plain());
  for (const Pdf* p : {&r.velocity_pdf, &r.force_pdf}) {
    double integral = 0.0;
    for (std::size_t i = 0; i < p->density.size(); ++i) {
      integral += p->density[i] * (p->edges[i + 1] - p->edges[i]);
    }
    EXPECT_NEAR(integral, 1.0, 1e-12);
    EXPECT_GT(p->outside_fraction, 0.1);
  }
  // Force above 100 m g: samples 334..499.
  EXPECT_DOUBLE_EQ(r.force_pdf.outside_fraction, 166.0 / 500.0);
  EXPECT_EQ(r.velocity_pdf.density.size(), 120u);
}

TEST(AnalyzeRun, BadSettingsThrowNamingTheField) {
  const Series s = Make(100, 0.1, 0.0);
  struct Case {
    const char* field;
    void (*spoil)(AnalysisDef&);
  };
  const Case cases[] = {
      {"omega_threshold", [](AnalysisDef& d) { d.omega_threshold = 0.0; }},
      {"omega_threshold", [](AnalysisDef& d) { d.omega_threshold = -1.0; }},
      {"min_stick_duration", [](AnalysisDef& d) { d.min_stick_duration = 0.0; }},
      {"skip_revolutions", [](AnalysisDef& d) { d.skip_revolutions = -0.5; }},
      {"velocity_bins", [](AnalysisDef& d) { d.velocity_bins = 0; }},
      {"velocity_max", [](AnalysisDef& d) { d.velocity_max = d.velocity_min; }},
      {"force_bins", [](AnalysisDef& d) { d.force_bins = -1; }},
      {"force_max", [](AnalysisDef& d) { d.force_max = -5.0; }},
      {"min_sticks_for_statistics", [](AnalysisDef& d) { d.min_sticks_for_statistics = -1; }},
      {"velocity_frame_interval", [](AnalysisDef& d) { d.velocity_frame_interval = -0.5; }},
      {"velocity_frame_interval", [](AnalysisDef& d) { d.velocity_frame_interval = std::nan(""); }},
      {"velocity_frame_interval", [](AnalysisDef& d) { d.velocity_frame_interval = HUGE_VAL; }},
      // Frames finer than the recorded samples (every 0.1 here) would only interpolate.
      {"velocity_frame_interval", [](AnalysisDef& d) { d.velocity_frame_interval = 0.05; }},
  };
  for (const Case& c : cases) {
    AnalysisDef def;
    c.spoil(def);
    try {
      Analyze(s, def);
      ADD_FAILURE() << c.field << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(ValidateAnalysisDef(AnalysisDef{}));
}

// --- The camera velocity (AnalysisDef::velocity_frame_interval) --------------------------------

// The intruder stands still until t = 30, then moves at 0.01 (7 thresholds): with frames every
// 0.55368 the velocities 0..53 are zero (frame 54 at 29.899 is the last before 30), so the stick
// lasts 53 frame intervals, wherever the recorded samples fall.
TEST(AnalyzeRun, CameraFramesGiveASticksOfWholeFrameIntervals) {
  Series s = Make(1000, 0.1, 0.0);  // t up to 99.9
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    s.intruder[i] = s.time[i] < 30.0 ? 1.5 : 1.5 + 0.01 * (s.time[i] - 30.0);
    s.omega[i] = 1.0;  // never stuck: with frames the recorded omega must not count
  }
  AnalysisDef def = Plain();
  def.velocity_frame_interval = kCameraFrameInterval;
  const double T = kCameraFrameInterval;
  const RunStatistics r = Analyze(s, def);
  ASSERT_EQ(r.n_sticks, 1);
  EXPECT_EQ(r.sticks[0].first, 0u);  // frame velocity indices
  EXPECT_EQ(r.sticks[0].last, 53u);
  EXPECT_NEAR(r.sticks[0].t_begin, 0.5 * T, 1e-12);
  EXPECT_NEAR(r.sticks[0].Duration(), 53 * T, 1e-12);
  EXPECT_EQ(r.creep_velocity, 0.0);
  // 180 frames fit in [0, 99.9] (180 T = 99.66): 180 velocities spanning 179 T.
  EXPECT_NEAR(r.stuck_fraction, 53.0 / 179.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.analysed_time, 99.9);  // still the recorded samples' span
  EXPECT_EQ(r.analysed_samples, 1000u);
  // The PDF is of the 180 frame velocities: 54 at zero, 126 at 0.01 (one straddles the start
  // of the motion and is slower).
  EXPECT_EQ(r.velocity_pdf.outside_fraction, 0.0);
  const double width = r.velocity_pdf.edges[1] - r.velocity_pdf.edges[0];
  double at_zero = 0.0;
  for (std::size_t b = 0; b < r.velocity_pdf.density.size(); ++b)
    if (r.velocity_pdf.edges[b] <= 0.0 && 0.0 < r.velocity_pdf.edges[b + 1])
      at_zero = r.velocity_pdf.density[b] * width;
  EXPECT_NEAR(at_zero, 54.0 / 180.0, 1e-12);
  // The force is still every recorded sample's: the ramp 0..999.
  EXPECT_DOUBLE_EQ(r.mean_force, 499.5);
}

// The frame grid starts at the first kept sample, after the transient cut.
TEST(AnalyzeRun, CameraFramesStartAtTheFirstKeptSample) {
  const double drive = 0.00432;
  Series s = Make(20000, 0.1, drive);  // kept from i = 14545 (the cut test below)
  AnalysisDef def = AnalysisDef{};
  def.velocity_frame_interval = 0.5;
  const RunStatistics r = Analyze(s, def);
  EXPECT_EQ(r.n_sticks, 0);
  // (1999.9 - 1454.5) / 0.5 = 1090.8: frames k = 0..1090, 1090 velocities, all at kMoving.
  const double width = r.velocity_pdf.edges[1] - r.velocity_pdf.edges[0];
  double total = 0.0;
  for (double d : r.velocity_pdf.density) total += d * width;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(r.analysed_samples, 20000u - 14545u);
}

// The default is the recorded omega: the same statistics, bit for bit, as the stick detection and
// the histogram of the recorded omega give, whatever theta_intruder holds.
TEST(AnalyzeRun, RecordedOmegaByDefaultIgnoresTheIntruderAngle) {
  Series s = Make(3000, 0.1, 0.0);
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    s.omega[i] = (i / 150) % 2 ? 0.00432 + 1e-4 * std::sin(0.7 * i) : 2e-4 + 1e-4 * std::sin(1.3 * i);
    s.intruder[i] = std::nan("");
  }
  const AnalysisDef def = Plain();
  ASSERT_EQ(def.velocity_frame_interval, 0.0);
  const RunStatistics r = Analyze(s, def);
  const std::vector<Stick> sticks = DetectSticks(s.time, s.omega, def.omega_threshold, def.min_stick_duration);
  ASSERT_EQ(r.sticks.size(), sticks.size());
  ASSERT_GT(sticks.size(), 5u);
  double stuck = 0.0;
  for (std::size_t k = 0; k < sticks.size(); ++k) {
    EXPECT_EQ(r.sticks[k].first, sticks[k].first);
    EXPECT_EQ(r.sticks[k].t_end, sticks[k].t_end);
    stuck += sticks[k].Duration();
  }
  EXPECT_EQ(r.stuck_fraction, stuck / (s.time.back() - s.time.front()));
  const Pdf pdf = NormalizedHistogram(s.omega, def.velocity_bins, def.velocity_min, def.velocity_max);
  EXPECT_EQ(r.velocity_pdf.density, pdf.density);
  EXPECT_EQ(r.velocity_pdf.outside_fraction, pdf.outside_fraction);
  EXPECT_FALSE(std::isnan(r.creep_velocity));

  // And a real angle in theta_intruder changes nothing.
  Series with_angle = s;
  with_angle.intruder = with_angle.time;
  const RunStatistics again = Analyze(with_angle, def);
  EXPECT_EQ(again.stuck_fraction, r.stuck_fraction);
  EXPECT_EQ(again.creep_velocity, r.creep_velocity);
  EXPECT_EQ(again.waiting_time, r.waiting_time);
  EXPECT_EQ(again.velocity_pdf.density, r.velocity_pdf.density);
}

TEST(AnalyzeRun, CameraFramesLongerThanTheKeptSpanMeasureNothing) {
  const Series s = Make(50, 0.1, 0.0);  // 4.9 time units
  AnalysisDef def = Plain();
  def.velocity_frame_interval = 3.0;  // 2 frames, 1 velocity
  const RunStatistics r = Analyze(s, def);
  EXPECT_EQ(r.n_sticks, 0);
  EXPECT_TRUE(std::isnan(r.stuck_fraction));
  EXPECT_DOUBLE_EQ(r.mean_force, 24.5);
}

TEST(AnalyzeRun, BadSeriesThrow) {
  const Series s = Make(100, 0.1, 0.001);
  std::vector<double> short_force(s.force.begin(), s.force.end() - 1);
  EXPECT_THROW(AnalyzeRun(s.time, s.theta, s.intruder, s.omega, short_force, Plain()), std::invalid_argument);
  std::vector<double> short_angle(s.intruder.begin(), s.intruder.end() - 1);
  EXPECT_THROW(AnalyzeRun(s.time, s.theta, short_angle, s.omega, s.force, Plain()), std::invalid_argument);
  std::vector<double> theta = s.theta;
  theta[50] = theta[49] - 1e-6;
  EXPECT_THROW(AnalyzeRun(s.time, theta, s.intruder, s.omega, s.force, Plain()), std::invalid_argument);
  std::vector<double> time = s.time;
  time[50] = time[49];
  EXPECT_THROW(AnalyzeRun(time, s.theta, s.intruder, s.omega, s.force, Plain()), std::invalid_argument);
}

}  // namespace
}  // namespace ss
