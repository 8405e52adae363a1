// Aggregation over seeds: means and standard errors by hand, NaN runs left out, PDFs pooled.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "analysis/seed_aggregate.h"

namespace ss {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RunStatistics MakeRun(double mean_force, double creep, double waiting, int n_sticks) {
  RunStatistics r;
  r.mean_force = mean_force;
  r.force_p10 = mean_force - 1.0;
  r.force_p90 = mean_force + 1.0;
  r.creep_velocity = creep;
  r.waiting_time = waiting;
  r.stuck_fraction = 0.5;
  r.n_sticks = n_sticks;
  r.few_sticks = n_sticks < 20;
  r.velocity_pdf = NormalizedHistogram({0.0, 0.5}, 2, 0.0, 1.0);
  r.force_pdf = NormalizedHistogram({0.75}, 2, 0.0, 1.0);
  return r;
}

TEST(Aggregate, MeanAndStandardErrorByHand) {
  // 1, 2, 4: mean 7/3, sample variance ((4/3)^2 + (1/3)^2 + (5/3)^2) / 2 = 7/3.
  const AggregateValue a = Aggregate({1.0, 2.0, 4.0});
  EXPECT_EQ(a.n, 3);
  EXPECT_DOUBLE_EQ(a.mean, 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.se, std::sqrt(7.0 / 3.0) / std::sqrt(3.0));
}

TEST(Aggregate, NaNIsLeftOut) {
  const AggregateValue a = Aggregate({kNaN, 1.0, 2.0, 4.0, kNaN});
  EXPECT_EQ(a.n, 3);
  EXPECT_DOUBLE_EQ(a.mean, 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.se, std::sqrt(7.0 / 3.0) / std::sqrt(3.0));
  const AggregateValue one = Aggregate({kNaN, 5.0});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.se));
  const AggregateValue none = Aggregate({kNaN, kNaN});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.se));
}

TEST(AggregateSeeds, PerSeedValuesAndCounts) {
  // The third run has no sticks: its creep and waiting time are NaN and must not count as 0.
  const std::vector<RunStatistics> runs = {MakeRun(1.0, 0.0002, 30.0, 25), MakeRun(2.0, 0.0004, kNaN, 1),
                                           MakeRun(4.0, kNaN, kNaN, 0)};
  const PointAggregate p = AggregateSeeds(runs);
  EXPECT_EQ(p.n_runs, 3);
  EXPECT_DOUBLE_EQ(p.mean_force.mean, 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.mean_force.se, std::sqrt(7.0 / 3.0) / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(p.force_p10.mean, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.force_p90.mean, 10.0 / 3.0);
  EXPECT_EQ(p.creep_velocity.n, 2);
  EXPECT_DOUBLE_EQ(p.creep_velocity.mean, 0.0003);
  EXPECT_DOUBLE_EQ(p.creep_velocity.se, std::sqrt(2.0 * 0.0001 * 0.0001) / std::sqrt(2.0));
  EXPECT_EQ(p.waiting_time.n, 1);
  EXPECT_EQ(p.waiting_time.mean, 30.0);
  EXPECT_TRUE(std::isnan(p.waiting_time.se));
  EXPECT_EQ(p.stuck_fraction.se, 0.0);
  EXPECT_EQ(p.total_sticks, 26);
  EXPECT_DOUBLE_EQ(p.n_sticks.mean, 26.0 / 3.0);
  EXPECT_EQ(p.few_stick_runs, 2);
}

TEST(AggregateSeeds, PdfsArePooledAsTheMeanDensity) {
  std::vector<RunStatistics> runs = {MakeRun(1.0, 0.0, 0.0, 0), MakeRun(1.0, 0.0, 0.0, 0), MakeRun(1.0, 0.0, 0.0, 0)};
  runs[1].force_pdf = NormalizedHistogram({0.25, 0.25, 0.25, 2.0}, 2, 0.0, 1.0);
  // A run with nothing in range has zero density; pooling it would lose normalisation.
  runs[2].force_pdf = NormalizedHistogram({5.0}, 2, 0.0, 1.0);
  const PointAggregate p = AggregateSeeds(runs);
  ASSERT_EQ(p.force_pdf.density.size(), 2u);
  EXPECT_DOUBLE_EQ(p.force_pdf.density[0], (0.0 + 2.0) / 2.0);
  EXPECT_DOUBLE_EQ(p.force_pdf.density[1], (2.0 + 0.0) / 2.0);
  EXPECT_DOUBLE_EQ(p.force_pdf.outside_fraction, (0.0 + 0.25 + 1.0) / 3.0);
  EXPECT_EQ(p.force_pdf.edges, runs[0].force_pdf.edges);
  EXPECT_DOUBLE_EQ(p.velocity_pdf.density[0], 1.0);
  EXPECT_DOUBLE_EQ(p.velocity_pdf.density[1], 1.0);
}

TEST(AggregateSeeds, PooledPdfOfAnalysedRunsIntegratesToOne) {
  AnalysisDef def;
  def.skip_revolutions = 0.0;
  std::vector<RunStatistics> runs;
  for (int seed = 0; seed < 4; ++seed) {
    std::vector<double> t, theta, w, f;
    for (int i = 0; i < 300; ++i) {
      t.push_back(0.1 * i);
      theta.push_back(0.0);
      w.push_back(0.0001 * ((i * (seed + 3)) % 200));
      f.push_back(0.5 * ((i * (seed + 7)) % 150));
    }
    runs.push_back(AnalyzeRun(t, theta, theta, w, f, def));
  }
  const PointAggregate p = AggregateSeeds(runs);
  for (const Pdf* pdf : {&p.velocity_pdf, &p.force_pdf}) {
    double integral = 0.0;
    for (std::size_t i = 0; i < pdf->density.size(); ++i) {
      integral += pdf->density[i] * (pdf->edges[i + 1] - pdf->edges[i]);
    }
    EXPECT_NEAR(integral, 1.0, 1e-12);
  }
}

TEST(PoolAllSamples, AJammedRunKeepsItsWeightOutsideTheRange) {
  // The bug the one rule fixes: run 2 jammed past the range and the in-range pool dropped it, so
  // the point's PDF looked like a free run's. Here every run weighs 1/3.
  std::vector<RunStatistics> runs = {MakeRun(1.0, 0.0, 0.0, 0), MakeRun(1.0, 0.0, 0.0, 0), MakeRun(1.0, 0.0, 0.0, 0)};
  runs[1].force_pdf = NormalizedHistogram({0.25, 0.25, 0.25, 2.0}, 2, 0.0, 1.0);
  runs[2].force_pdf = NormalizedHistogram({5.0}, 2, 0.0, 1.0);
  const Pdf p = AggregateSeeds(runs).force_pdf_pooled;
  ASSERT_EQ(p.density.size(), 2u);
  // Run 0: all in bin 1 (density 2); run 1: 3 of 4 in bin 0 (density 2, in range 3/4); run 2: none.
  EXPECT_DOUBLE_EQ(p.density[0], (0.0 + 2.0 * 0.75 + 0.0) / 3.0);
  EXPECT_DOUBLE_EQ(p.density[1], (2.0 + 0.0 + 0.0) / 3.0);
  EXPECT_DOUBLE_EQ(p.outside_fraction, (0.0 + 0.25 + 1.0) / 3.0);
  // Bins and outside share together hold all samples.
  EXPECT_NEAR(0.5 * (p.density[0] + p.density[1]) + p.outside_fraction, 1.0, 1e-15);
  EXPECT_EQ(p.edges, runs[0].force_pdf.edges);
}

TEST(PoolAllSamples, RunsWithoutSamplesAreLeftOutAndNoneLeavesNoPool) {
  const Pdf empty = NormalizedHistogram({}, 2, 0.0, 1.0), one = NormalizedHistogram({0.75}, 2, 0.0, 1.0);
  const Pdf p = PoolAllSamples({empty, one});
  EXPECT_DOUBLE_EQ(p.density[1], 2.0);
  EXPECT_DOUBLE_EQ(p.outside_fraction, 0.0);
  const Pdf none = PoolAllSamples({empty, empty});
  EXPECT_EQ(none.density, std::vector<double>(2, 0.0));
  EXPECT_TRUE(std::isnan(none.outside_fraction));
  EXPECT_THROW(PoolAllSamples({one, NormalizedHistogram({0.5}, 3, 0.0, 1.0)}), std::invalid_argument);
}

TEST(AggregateSeeds, PercentileErrorsAndStickRisesOverAllSticks) {
  std::vector<RunStatistics> runs = {MakeRun(1.0, 0.0, 0.0, 0), MakeRun(2.0, 0.0, 0.0, 0), MakeRun(4.0, 0.0, 0.0, 0)};
  runs[0].stick_rises = {{0.9, 0.99}, {1.0, 0.98}};
  runs[1].stick_rises = {{0.8, 0.97}};
  runs[2].stick_rises_stored = false;  // stored before the rises: left out, counted
  const PointAggregate p = AggregateSeeds(runs);
  // force_p10 = mean_force - 1: 0, 1, 3.
  EXPECT_DOUBLE_EQ(p.force_p10.se, Aggregate({0.0, 1.0, 3.0}).se);
  EXPECT_DOUBLE_EQ(p.force_p90.se, Aggregate({2.0, 3.0, 5.0}).se);
  EXPECT_EQ(p.stick_rise.n, 3);
  EXPECT_DOUBLE_EQ(p.stick_rise.mean, 0.9);
  EXPECT_DOUBLE_EQ(p.stick_rise.se, Aggregate({0.9, 1.0, 0.8}).se);
  EXPECT_DOUBLE_EQ(p.stick_rise_r2_median, 0.98);
  EXPECT_EQ(p.runs_without_stick_rises, 1);
}

TEST(AggregateSeeds, DifferentEdgesThrow) {
  std::vector<RunStatistics> runs = {MakeRun(1.0, 0.0, 0.0, 0), MakeRun(1.0, 0.0, 0.0, 0)};
  runs[1].velocity_pdf = NormalizedHistogram({0.5}, 2, 0.0, 2.0);
  EXPECT_THROW(AggregateSeeds(runs), std::invalid_argument);
  runs[1].velocity_pdf = NormalizedHistogram({0.5}, 3, 0.0, 1.0);
  EXPECT_THROW(AggregateSeeds(runs), std::invalid_argument);
}

TEST(AggregateSeeds, NoRuns) {
  const PointAggregate p = AggregateSeeds({});
  EXPECT_EQ(p.n_runs, 0);
  EXPECT_EQ(p.total_sticks, 0);
  EXPECT_TRUE(std::isnan(p.mean_force.mean));
  EXPECT_EQ(p.mean_force.n, 0);
  EXPECT_TRUE(p.force_pdf.density.empty());
  EXPECT_TRUE(std::isnan(p.force_pdf.outside_fraction));
}

}  // namespace
}  // namespace ss
