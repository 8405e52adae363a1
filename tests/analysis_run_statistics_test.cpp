// One run's statistics on constructed series: transient cut, creep velocity, waiting time,
// stuck fraction, force statistics, and the degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/run_statistics.h"

namespace ss {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kMoving = 0.00432;

struct Series {
  std::vector<double> time, theta, omega, force;
};

// Samples every dt; theta_drive = drive * t; intruder moving at the drive speed; force ramp.
Series Make(std::size_t n, double dt, double drive) {
  Series s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    s.time.push_back(t);
    s.theta.push_back(drive * t);
    s.omega.push_back(kMoving);
    s.force.push_back(static_cast<double>(i));
  }
  return s;
}

RunStatistics Analyze(const Series& s, const AnalysisDef& def) {
  return AnalyzeRun(s.time, s.theta, s.omega, s.force, def);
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
  Stuck(s, 0, 9, 0.0);          // 10 samples at 0
  Stuck(s, 50, 89, 0.0010);     // 40 samples at 0.001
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
  Stuck(s, 1000, 1500, 0.0);                       // inside the transient: ignored
  Stuck(s, first_kept - 200, first_kept + 199, 0.0);  // straddles the cut: kept part, 19.9
  Stuck(s, 20000, 20300, 0.0);                     // after: 30.0

  const RunStatistics r = AnalyzeRun(s.time, s.theta, s.omega, s.force, AnalysisDef{});
  EXPECT_EQ(r.analysed_samples, n - first_kept);
  EXPECT_DOUBLE_EQ(r.analysed_time, s.time[n - 1] - s.time[first_kept]);
  EXPECT_EQ(r.mean_force, 2.0);  // no trace of the transient's 1000
  EXPECT_EQ(r.force_p90, 2.0);
  ASSERT_EQ(r.n_sticks, 2);
  EXPECT_EQ(r.sticks[0].first, first_kept);          // indices into the full series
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
  const RunStatistics none = AnalyzeRun(shorter.time, shorter.theta, shorter.omega,
                                        shorter.force, two);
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

TEST(AnalyzeRun, BadSeriesThrow) {
  const Series s = Make(100, 0.1, 0.001);
  std::vector<double> short_force(s.force.begin(), s.force.end() - 1);
  EXPECT_THROW(AnalyzeRun(s.time, s.theta, s.omega, short_force, Plain()),
               std::invalid_argument);
  std::vector<double> theta = s.theta;
  theta[50] = theta[49] - 1e-6;
  EXPECT_THROW(AnalyzeRun(s.time, theta, s.omega, s.force, Plain()), std::invalid_argument);
  std::vector<double> time = s.time;
  time[50] = time[49];
  EXPECT_THROW(AnalyzeRun(time, s.theta, s.omega, s.force, Plain()), std::invalid_argument);
}

}  // namespace
}  // namespace ss
