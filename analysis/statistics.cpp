#include "analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ss {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 99% quantiles of chi-square with 1..30 degrees of freedom (scipy.stats.chi2.ppf).
constexpr double kChiSquare99[30] = {
    6.634897,  9.210340,  11.344867, 13.276704, 15.086272, 16.811894, 18.475307, 20.090235, 21.665994, 23.209251,
    24.724970, 26.216967, 27.688250, 29.141238, 30.577914, 31.999927, 33.408664, 34.805306, 36.190869, 37.566235,
    38.932173, 40.289360, 41.638398, 42.979820, 44.314105, 45.641683, 46.962942, 48.278236, 49.587884, 50.892181};

double ChiSquare99(std::size_t dof) {
  if (dof >= 1 && dof <= 30) return kChiSquare99[dof - 1];
  // Wilson-Hilferty; within 0.05% of the exact quantile beyond 30 degrees of freedom.
  const double k = static_cast<double>(dof);
  const double z = 2.3263478740408408;  // standard normal 99% quantile
  const double c = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
  return k * c * c * c;
}

struct Level {
  std::size_t n;    // blocks
  double variance;  // biased variance of the blocks
  double gamma;     // lag-1 autocovariance of the blocks
};

}  // namespace

AggregateValue Aggregate(const std::vector<double>& values) {
  AggregateValue a;
  double sum = 0.0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++a.n;
  }
  if (a.n == 0) {
    a.mean = a.se = kNaN;
    return a;
  }
  a.mean = sum / a.n;
  if (a.n < 2) {
    a.se = kNaN;
    return a;
  }
  double ss = 0.0;
  for (double v : values) {
    if (!std::isnan(v)) ss += (v - a.mean) * (v - a.mean);
  }
  a.se = std::sqrt(ss / (a.n - 1)) / std::sqrt(static_cast<double>(a.n));
  return a;
}

double Mean(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double Percentile(const std::vector<double>& x, double q) {
  if (!(q >= 0.0 && q <= 100.0)) {
    throw std::invalid_argument("Percentile: q must be in [0, 100]");
  }
  if (x.empty()) return kNaN;
  for (double v : x) {
    if (std::isnan(v)) return kNaN;
  }
  std::vector<double> s(x);
  std::sort(s.begin(), s.end());
  const double p = q / 100.0 * static_cast<double>(s.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(p));
  if (i + 1 >= s.size()) return s.back();
  const double f = p - static_cast<double>(i);
  return s[i] + f * (s[i + 1] - s[i]);
}

BlockingResult BlockAverage(const std::vector<double>& x) {
  BlockingResult r;
  r.mean = Mean(x);
  if (x.size() < 2) {
    r.se = kNaN;
    r.n_blocks = x.size();
    return r;
  }

  std::vector<Level> levels;
  std::vector<double> b(x);
  while (b.size() >= 2) {
    const std::size_t n = b.size();
    const double mu = Mean(b);
    double var = 0.0, gamma = 0.0;
    for (std::size_t i = 0; i < n; ++i) var += (b[i] - mu) * (b[i] - mu);
    for (std::size_t i = 0; i + 1 < n; ++i) gamma += (b[i] - mu) * (b[i + 1] - mu);
    levels.push_back(Level{n, var / static_cast<double>(n), gamma / static_cast<double>(n)});
    for (std::size_t i = 0; i < n / 2; ++i) b[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    b.resize(n / 2);
  }

  auto sigma = [&](std::size_t k) { return std::sqrt(levels[k].variance / static_cast<double>(levels[k].n - 1)); };

  // M_k for every k, accumulated from the top level down. A level whose blocks are all equal
  // carries no evidence of correlation (and its sigma is 0).
  const std::size_t d = levels.size();
  std::vector<double> m(d + 1, 0.0);
  for (std::size_t k = d; k-- > 0;) {
    const Level& l = levels[k];
    const double ratio = l.variance > 0.0 ? l.gamma / l.variance : 0.0;
    m[k] = m[k + 1] + static_cast<double>(l.n) * ratio * ratio;
  }
  std::size_t chosen = d - 1;
  for (std::size_t k = 0; k < d; ++k) {
    if (m[k] < ChiSquare99(d - k)) {
      chosen = k;
      break;
    }
  }

  r.level = chosen;
  r.n_blocks = levels[chosen].n;
  r.converged = levels[chosen].n >= BlockingResult::kMinBlocks;
  if (r.converged) {
    // At the accepted level the blocks may keep a lag-1 correlation rho too small to detect; it
    // still biases sigma low (by ~7% for an AR(1) of a = 0.9 at 2^16 samples). Block means of
    // blocks longer than the correlation time are correlated at lag 1 only, so to first order
    // var(mean) = sigma^2 (1 + 2 rho). On AR(1) series this removes the bias and lowers the
    // rms error, at a small cost in noise for white noise. (Only with many blocks: with n
    // blocks the estimate of rho is biased by about -1/n.)
    const Level& c = levels[chosen];
    const double rho = c.variance > 0.0 ? c.gamma / c.variance : 0.0;
    r.se = sigma(chosen) * std::sqrt(std::max(0.0, 1.0 + 2.0 * rho));
    return r;
  }
  // Too short to decorrelate: the plateau was not reached, so report its best lower bound.
  r.se = sigma(chosen);
  bool any = false;
  double best = 0.0;
  for (std::size_t k = 0; k < d; ++k) {
    if (levels[k].n >= BlockingResult::kMinBlocks) {
      best = std::max(best, sigma(k));
      any = true;
    }
  }
  if (any) r.se = best;
  return r;
}

double BlockStandardError(const std::vector<double>& x) { return BlockAverage(x).se; }

}  // namespace ss
