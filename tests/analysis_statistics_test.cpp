// Mean, numpy-style percentiles, and the block-averaging standard error of correlated series.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/statistics.h"

namespace ss {
namespace {

// x_{i+1} = a x_i + e_i, unit-variance innovations, started in the stationary state, so
// var(x) = 1 / (1 - a^2) and the standard error of the mean is sigma sqrt((1 + a) / (1 - a) / N).
std::vector<double> Ar1(double a, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<double> x(n);
  double v = e(rng) / std::sqrt(1.0 - a * a);
  for (double& xi : x) {
    xi = v;
    v = a * v + e(rng);
  }
  return x;
}

double Ar1StandardError(double a, std::size_t n) {
  const double sigma = 1.0 / std::sqrt(1.0 - a * a);
  return sigma * std::sqrt((1.0 + a) / (1.0 - a) / static_cast<double>(n));
}

double NaiveStandardError(const std::vector<double>& x) {
  const double m = Mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1)) / std::sqrt(static_cast<double>(x.size()));
}

TEST(Mean, ClosedForm) {
  EXPECT_DOUBLE_EQ(Mean({1.0, 2.0, 3.0, 4.0}), 2.5);
  EXPECT_TRUE(std::isnan(Mean({})));
}

TEST(Percentile, MatchesNumpyLinear) {
  // numpy.percentile([3, 1, 4, 1, 5, 9, 2, 6, 5, 3.5], q); sorted 1 1 2 3 3.5 4 5 5 6 9.
  const std::vector<double> x = {3, 1, 4, 1, 5, 9, 2, 6, 5, 3.5};
  EXPECT_DOUBLE_EQ(Percentile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(x, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(x, 25.0), 2.25);
  EXPECT_DOUBLE_EQ(Percentile(x, 50.0), 3.75);
  EXPECT_DOUBLE_EQ(Percentile(x, 62.5), 4.625);
  EXPECT_DOUBLE_EQ(Percentile(x, 90.0), 6.3);
  EXPECT_DOUBLE_EQ(Percentile(x, 100.0), 9.0);
  EXPECT_EQ(Percentile({7.0}, 37.0), 7.0);
}

TEST(Percentile, EmptyOrNaNGivesNaNAndBadQThrows) {
  EXPECT_TRUE(std::isnan(Percentile({}, 50.0)));
  EXPECT_TRUE(std::isnan(Percentile({1.0, std::nan(""), 3.0}, 50.0)));
  EXPECT_THROW(Percentile({1.0}, -1.0), std::invalid_argument);
  EXPECT_THROW(Percentile({1.0}, 100.5), std::invalid_argument);
  EXPECT_THROW(Percentile({1.0}, std::nan("")), std::invalid_argument);
}

TEST(BlockStandardError, Ar1MatchesTheAnalyticValueAndDwarfsTheNaiveOne) {
  // a = 0.9: correlation time ~ 10 samples, true SE sqrt(19) = 4.4 times the naive one.
  const double a = 0.9;
  const std::size_t n = 1u << 15;
  const double exact = Ar1StandardError(a, n);
  double ratio_sum = 0.0;
  const int seeds = 10;
  for (int s = 0; s < seeds; ++s) {
    const auto x = Ar1(a, n, 100u + static_cast<unsigned>(s));
    const BlockingResult r = BlockAverage(x);
    EXPECT_TRUE(r.converged) << "seed " << s;
    EXPECT_NEAR(r.se / exact, 1.0, 0.2) << "seed " << s;
    EXPECT_GT(r.se, 3.0 * NaiveStandardError(x)) << "seed " << s;
    EXPECT_EQ(r.se, BlockStandardError(x));
    ratio_sum += r.se / exact;
  }
  // Over the seeds the estimate is unbiased to well within its scatter.
  EXPECT_NEAR(ratio_sum / seeds, 1.0, 0.08);
}

TEST(BlockStandardError, StrongCorrelationAndOddLength) {
  const double a = 0.98;  // correlation time ~ 50 samples
  const std::size_t n = 100001;
  const auto x = Ar1(a, n, 5);
  const BlockingResult r = BlockAverage(x);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.se / Ar1StandardError(a, n), 1.0, 0.2);
  EXPECT_GT(r.level, 4u);  // blocks well beyond the correlation time
}

TEST(BlockStandardError, WhiteNoiseIsTheNaiveValue) {
  const auto x = Ar1(0.0, 20000, 11);
  const BlockingResult r = BlockAverage(x);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.se / NaiveStandardError(x), 1.0, 0.1);
}

TEST(BlockStandardError, DegenerateSeries) {
  EXPECT_EQ(BlockStandardError(std::vector<double>(1000, 3.0)), 0.0);
  // Alternating +1, -1: the mean is pinned far better than sigma / sqrt(N) says.
  std::vector<double> alternating(1024);
  for (std::size_t i = 0; i < alternating.size(); ++i) alternating[i] = i % 2 ? 1.0 : -1.0;
  EXPECT_EQ(BlockStandardError(alternating), 0.0);
  EXPECT_TRUE(std::isnan(BlockStandardError({})));
  EXPECT_TRUE(std::isnan(BlockStandardError({1.0})));
  EXPECT_FALSE(std::isnan(BlockStandardError({1.0, 2.0})));
}

TEST(BlockStandardError, SeriesShorterThanItsCorrelationIsFlagged) {
  // A slow ramp plus noise never decorrelates: not converged, and the reported value is still
  // far above the naive one.
  std::mt19937 rng(3);
  std::normal_distribution<double> e(0.0, 0.01);
  std::vector<double> x(4096);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1e-3 * static_cast<double>(i) + e(rng);
  const BlockingResult r = BlockAverage(x);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.se, 10.0 * NaiveStandardError(x));
}

}  // namespace
}  // namespace ss
