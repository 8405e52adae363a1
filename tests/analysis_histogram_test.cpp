// Normalised histograms: the PDFs integrate to 1 over the in-range samples, and the rest is
// reported, not lost.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/histogram.h"

namespace ss {
namespace {

double Integral(const Pdf& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.density.size(); ++i) {
    sum += p.density[i] * (p.edges[i + 1] - p.edges[i]);
  }
  return sum;
}

TEST(NormalizedHistogram, IntegratesToOneAndCountsTheOutsideFraction) {
  std::mt19937 rng(42);
  std::normal_distribution<double> g(0.01, 0.008);
  std::vector<double> x(10000);
  for (double& v : x) v = g(rng);
  const Pdf p = NormalizedHistogram(x, 120, -0.002, 0.022);
  ASSERT_EQ(p.edges.size(), 121u);
  ASSERT_EQ(p.density.size(), 120u);
  EXPECT_EQ(p.edges.front(), -0.002);
  EXPECT_EQ(p.edges.back(), 0.022);
  EXPECT_NEAR(Integral(p), 1.0, 1e-12);
  std::size_t outside = 0;
  for (double v : x) outside += (v < -0.002 || v > 0.022) ? 1 : 0;
  ASSERT_GT(outside, 500u);  // the test means something: many samples are out of range
  EXPECT_DOUBLE_EQ(p.outside_fraction, static_cast<double>(outside) / 10000.0);
}

TEST(NormalizedHistogram, KnownDensities) {
  // Two of three samples in [0, 0.5), one in [0.5, 1]: densities (2/3)/0.5 and (1/3)/0.5.
  const Pdf p = NormalizedHistogram({0.1, 0.2, 0.6, 1.5}, 2, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(p.density[0], 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.density[1], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.outside_fraction, 0.25);
}

TEST(NormalizedHistogram, EndpointsAndInteriorEdges) {
  // x == hi goes in the last bin, x == lo in the first, and a sample sitting exactly on an
  // interior edge in the bin above it, even where (x - lo) / width rounds the other way.
  const Pdf at_hi = NormalizedHistogram({100.0}, 100, 0.0, 100.0);
  EXPECT_GT(at_hi.density[99], 0.0);
  EXPECT_EQ(at_hi.outside_fraction, 0.0);
  const Pdf at_lo = NormalizedHistogram({0.0}, 100, 0.0, 100.0);
  EXPECT_GT(at_lo.density[0], 0.0);

  const Pdf grid = NormalizedHistogram({}, 120, -0.002, 0.022);
  for (std::size_t i = 0; i < 120; ++i) {
    const Pdf p = NormalizedHistogram({grid.edges[i]}, 120, -0.002, 0.022);
    ASSERT_GT(p.density[i], 0.0) << "edge " << i;
  }
}

TEST(NormalizedHistogram, NothingInRangeGivesZeroDensity) {
  const Pdf p = NormalizedHistogram({-1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}, 10, 0.0, 1.0);
  for (double d : p.density) EXPECT_EQ(d, 0.0);
  EXPECT_EQ(p.outside_fraction, 1.0);  // NaN samples are outside too
  const Pdf empty = NormalizedHistogram({}, 10, 0.0, 1.0);
  for (double d : empty.density) EXPECT_EQ(d, 0.0);
  EXPECT_TRUE(std::isnan(empty.outside_fraction));
  EXPECT_EQ(empty.edges.size(), 11u);
}

TEST(NormalizedHistogram, BadSettingsThrow) {
  EXPECT_THROW(NormalizedHistogram({1.0}, 0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NormalizedHistogram({1.0}, -3, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NormalizedHistogram({1.0}, 10, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NormalizedHistogram({1.0}, 10, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NormalizedHistogram({1.0}, 10, 0.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
}  // namespace ss
