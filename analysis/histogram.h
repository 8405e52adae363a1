// Normalised histograms (probability densities) of a recorded series, as in the paper's
// velocity and force PDFs.
#pragma once

#include <vector>

namespace ss {

struct Pdf {
  std::vector<double> edges;      // bins + 1 increasing bin edges, edges.front() = lo, back() = hi
  std::vector<double> density;    // per bin, in 1 / (unit of x); integrates to 1 over the range
  double outside_fraction = 0.0;  // fraction of all samples outside [lo, hi] (NaN ones included)
};

// Uniform bins on [lo, hi]; bin i holds edges[i] <= x < edges[i+1], and x == hi goes in the last
// bin. density[i] = count[i] / (in_range * width[i]), so sum(density * width) == 1 whenever any
// sample is in range, and density is all zeros otherwise. Samples out of range (or NaN) are
// not in the density; they are counted in outside_fraction. An empty x gives zero density and
// outside_fraction = NaN (there is no fraction of nothing).
// Throws std::invalid_argument when bins <= 0 or !(lo < hi) or lo, hi are not finite.
Pdf NormalizedHistogram(const std::vector<double>& x, int bins, double lo, double hi);

}  // namespace ss
