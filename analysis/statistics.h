// Summary statistics of one recorded series: mean, percentiles, and the standard error of the
// mean of a correlated series.
#pragma once

#include <cstddef>
#include <vector>

namespace ss {

// Mean and standard error of independent values (runs of one point, sticks of one run).
struct AggregateValue {
  double mean = 0.0;  // mean of the values, NaN ones left out; NaN when none is left
  double se = 0.0;    // sample standard deviation (n - 1) / sqrt(n); NaN when n < 2
  int n = 0;          // values that contributed (non-NaN)
};

// Mean and standard error of values, ignoring NaN.
AggregateValue Aggregate(const std::vector<double>& values);

// Arithmetic mean; NaN for an empty x (and whenever x holds a NaN).
double Mean(const std::vector<double>& x);

// The q-th percentile, q in [0, 100], by linear interpolation between the sorted samples
// (numpy.percentile's default, "linear"): position p = q/100 * (n-1), value
// s[floor p] + (p - floor p) * (s[floor p + 1] - s[floor p]). NaN for an empty x or when x holds
// a NaN (as numpy). Throws std::invalid_argument when q is outside [0, 100] or NaN.
double Percentile(const std::vector<double>& x, double q);

// Why blocking: a run records every 0.1 time units, but the spring force changes over a whole
// stick-slip cycle (tens to hundreds of time units), so successive samples are nearly equal.
// The naive sigma / sqrt(N) treats them as independent and comes out many times too small.
//
// The method (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)): replace the series by the
// means of adjacent pairs, again and again (an odd last sample is dropped at each level). At
// level k, with n_k blocks of 2^k samples, sigma_k^2 = var_k / (n_k - 1), var_k the biased
// variance of the blocks; it rises with k and levels off once blocks are longer than the
// correlation time, where it equals the variance of the mean.
//
// Where to stop (Jonsson, Phys. Rev. E 98, 043304 (2018)): instead of eyeballing the plateau,
// test whether the blocks at levels >= k are uncorrelated. With gamma_j the lag-1
// autocovariance of the blocks at level j, M_k = sum_{j >= k} n_j (gamma_j / var_j)^2 is
// chi-square with (levels - k) degrees of freedom if they are; the first k with M_k below its
// 99% quantile is chosen. Unlike "the maximum over levels", this does not pick the upward noise
// of the top levels, and it says when the data are too short. When the chosen level has at least
// kMinBlocks blocks, its sigma_k is then multiplied by sqrt(1 + 2 rho_k), rho_k = gamma_k / var_k, for the correlation left below the
// test's sensitivity (without it the estimate runs 5-15% low on strongly correlated AR(1) data).
struct BlockingResult {
  double mean = 0.0;
  double se = 0.0;           // standard error of the mean
  std::size_t level = 0;     // blocking level used: blocks of 2^level samples
  std::size_t n_blocks = 0;  // blocks at that level
  // True when the test accepted a level with at least kMinBlocks blocks, so se is good to roughly
  // 1 / sqrt(2 (n_blocks - 1)) <= 18%. When false the series is too short for its correlation
  // time and se is the largest sigma_k over the levels with at least kMinBlocks blocks: a lower
  // bound (or, with fewer than kMinBlocks samples, the accepted level's noisy value).
  bool converged = false;

  static constexpr std::size_t kMinBlocks = 16;
};

// NaN mean and se for fewer than 2 samples; se = 0 for a constant series.
BlockingResult BlockAverage(const std::vector<double>& x);

// BlockAverage(x).se.
double BlockStandardError(const std::vector<double>& x);

}  // namespace ss
