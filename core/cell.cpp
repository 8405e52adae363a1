#include "core/cell.h"

#include <cmath>
#include <limits>

#include "core/units.h"

namespace ss {

namespace {

// Table I of the paper: packing fraction and the numbers of large and small grains.
struct TableRow {
  double phi;
  int large;
  int small;
};
constexpr TableRow kTableI[] = {
    {0.6480, 245, 676}, {0.6589, 250, 685}, {0.6691, 253, 697}, {0.6797, 257, 708}, {0.6899, 260, 720},
    {0.6998, 264, 730}, {0.7104, 268, 741}, {0.7203, 272, 751}, {0.7308, 276, 762}, {0.7414, 280, 773},
    {0.7513, 284, 783}, {0.7619, 288, 794}, {0.7724, 292, 805}, {0.7824, 296, 815},
};

double DiskArea(double diameter) { return 0.25 * kPi * diameter * diameter; }

}  // namespace

const char* ToString(RingPlacement placement) { return placement == RingPlacement::kBase ? "base" : "centre"; }

double BaseRadius(const TriangleRing& ring) {
  const double offset = ring.placement == RingPlacement::kCentre ? ring.side * std::sqrt(3.0) / 6.0 : 0.0;
  return ring.apex_outward ? ring.radius - offset : ring.radius + offset;
}

double ApexRadius(const TriangleRing& ring) {
  const double height = ring.side * std::sqrt(3.0) / 2.0;
  return ring.apex_outward ? BaseRadius(ring) + height : BaseRadius(ring) - height;
}

// The free area of the channel: the annulus between the circles through the triangle apexes, so
// the triangles and the gaps between them are excluded. Table I's counts give phi 0.83-0.90%
// above the paper's values by this formula, the same offset for every row
// (tests/core_cell_test.cpp).
double ChannelArea(const CellDef& cell) {
  const double r_in = ApexRadius(cell.inner);
  const double r_out = ApexRadius(cell.outer);
  return kPi * (r_out * r_out - r_in * r_in);
}

double GrainArea(const GrainCounts& counts) {
  return counts.large * DiskArea(kLargeDiameter) + counts.small * DiskArea(kSmallDiameter);
}

double PackingFraction(const CellDef& cell, const GrainCounts& counts) { return GrainArea(counts) / ChannelArea(cell); }

GrainCounts CountsForPhi(const CellDef& cell, double phi) {
  const CellDef paper_cell;
  // Either reading of where the rings sit is the paper's cell: its Table I counts apply.
  const bool is_paper_cell = cell.inner.radius == paper_cell.inner.radius &&
                             cell.outer.radius == paper_cell.outer.radius && cell.inner.side == paper_cell.inner.side &&
                             cell.outer.side == paper_cell.outer.side && cell.inner.count == paper_cell.inner.count &&
                             cell.outer.count == paper_cell.outer.count;
  if (is_paper_cell) {
    for (const TableRow& row : kTableI) {
      if (std::abs(row.phi - phi) < 1e-4) return {row.large, row.small};
    }
  }
  // Otherwise: the total N whose 1:2.75 split fills phi of the channel most closely.
  const double small_per_large = 1.0 / kLargeToSmallNumberRatio;  // 2.75, exactly in double
  const double mean_area =
      (DiskArea(kLargeDiameter) + small_per_large * DiskArea(kSmallDiameter)) / (1.0 + small_per_large);
  const int n_guess = static_cast<int>(std::lround(phi * ChannelArea(cell) / mean_area));
  GrainCounts best;
  double best_error = std::numeric_limits<double>::infinity();
  for (int n = std::max(1, n_guess - 3); n <= n_guess + 3; ++n) {
    const int large = static_cast<int>(std::lround(n / (1.0 + small_per_large)));
    const GrainCounts counts{large, n - large};
    const double error = std::abs(PackingFraction(cell, counts) - phi);
    if (error < best_error) {
      best_error = error;
      best = counts;
    }
  }
  return best;
}

}  // namespace ss
