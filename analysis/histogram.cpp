#include "analysis/histogram.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ss {

Pdf NormalizedHistogram(const std::vector<double>& x, int bins, double lo, double hi) {
  if (bins <= 0) {
    throw std::invalid_argument("NormalizedHistogram: bins must be > 0");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    throw std::invalid_argument("NormalizedHistogram: need finite lo < hi");
  }

  const std::size_t nb = static_cast<std::size_t>(bins);
  Pdf pdf;
  pdf.edges.resize(nb + 1);
  for (std::size_t i = 0; i <= nb; ++i) {
    pdf.edges[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(nb);
  }
  pdf.edges[nb] = hi;  // exact, whatever the rounding above

  std::vector<double> count(nb, 0.0);
  std::size_t in_range = 0;
  for (double v : x) {
    if (!(v >= lo && v <= hi)) {
      continue;  // out of range or NaN
    }
    // The arithmetic guess can be one off near an edge; the edges themselves decide.
    double guess = std::floor((v - lo) / (hi - lo) * static_cast<double>(nb));
    std::size_t b = guess < 0.0 ? 0 : static_cast<std::size_t>(guess);
    if (b >= nb) b = nb - 1;
    if (b > 0 && v < pdf.edges[b]) --b;
    if (b + 1 < nb && v >= pdf.edges[b + 1]) ++b;
    count[b] += 1.0;
    ++in_range;
  }

  pdf.density.assign(nb, 0.0);
  if (in_range > 0) {
    for (std::size_t i = 0; i < nb; ++i) {
      pdf.density[i] = count[i] / (static_cast<double>(in_range) * (pdf.edges[i + 1] - pdf.edges[i]));
    }
  }
  pdf.outside_fraction = x.empty() ? std::numeric_limits<double>::quiet_NaN()
                                   : static_cast<double>(x.size() - in_range) / static_cast<double>(x.size());
  return pdf;
}

}  // namespace ss
