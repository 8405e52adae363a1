#include "core/packing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/units.h"

namespace ss {

// Packing Notes
// Random sequential addition jams near phi 0.55 in 2D, far below Table I's 0.78. So grains are
// dropped at uniformly random places, overlapping, and the overlaps are relaxed away: each sweep
// pushes every overlapping pair apart by its overlap (Gauss-Seidel) and puts grains back inside
// the apex circles and out of the intruder's place. Below jamming (~0.84 for this mixture) the
// overlaps vanish; radii grow from 90% to full size over the first sweeps, which helps the pack
// spread before it is tight. Walls are the circles through the triangle apexes, so no grain starts
// inside a triangle or between two.

namespace {

// The seed alone fixes the packing: mt19937_64 is specified by the standard, and the conversion
// to [0, 1) is done here rather than by std::uniform_real_distribution (implementation-defined).
double Uniform01(std::mt19937_64& rng) { return (rng() >> 11) * 0x1.0p-53; }

struct Bounds {
  double r_in, r_out;       // apex circles
  double ix, iy, i_radius;  // the intruder's place
};

// A uniform grid of cells at least one large diameter wide, rebuilt every sweep.
class NeighbourGrid {
 public:
  NeighbourGrid(double half_extent, double cell_size)
      : origin_(-half_extent),
        size_(cell_size),
        n_(static_cast<int>(std::ceil(2.0 * half_extent / cell_size)) + 1),
        heads_(static_cast<std::size_t>(n_) * n_) {}

  void Rebuild(const std::vector<GrainPlacement>& grains) {
    std::fill(heads_.begin(), heads_.end(), -1);
    next_.assign(grains.size(), -1);
    for (std::size_t i = 0; i < grains.size(); ++i) {
      const int c = CellOf(grains[i].x, grains[i].y);
      next_[i] = heads_[c];
      heads_[c] = static_cast<int>(i);
    }
  }

  template <typename Visit>
  void ForNeighbours(double x, double y, Visit visit) const {
    const int cx = Clamp(static_cast<int>((x - origin_) / size_));
    const int cy = Clamp(static_cast<int>((y - origin_) / size_));
    for (int gy = std::max(0, cy - 1); gy <= std::min(n_ - 1, cy + 1); ++gy)
      for (int gx = std::max(0, cx - 1); gx <= std::min(n_ - 1, cx + 1); ++gx)
        for (int j = heads_[gy * n_ + gx]; j >= 0; j = next_[j]) visit(j);
  }

 private:
  int Clamp(int c) const { return std::min(std::max(c, 0), n_ - 1); }
  int CellOf(double x, double y) const {
    return Clamp(static_cast<int>((y - origin_) / size_)) * n_ + Clamp(static_cast<int>((x - origin_) / size_));
  }

  double origin_, size_;
  int n_;
  std::vector<int> heads_, next_;
};

// Moves a grain back inside the channel and out of the intruder's place; returns the overlap.
double ConfineToBounds(GrainPlacement& g, double radius, const Bounds& b) {
  double worst = 0.0;
  const double r = std::hypot(g.x, g.y);
  const double lo = b.r_in + radius, hi = b.r_out - radius;
  if (r < lo || r > hi) {
    const double target = std::clamp(r, lo, hi);
    worst = std::abs(target - r);
    const double scale = r > 0.0 ? target / r : 1.0;
    g.x = r > 0.0 ? g.x * scale : target;
    g.y *= scale;
  }
  const double dx = g.x - b.ix, dy = g.y - b.iy;
  const double dist = std::hypot(dx, dy), min_dist = b.i_radius + radius;
  if (dist < min_dist && dist > 0.0) {
    worst = std::max(worst, min_dist - dist);
    g.x = b.ix + dx * min_dist / dist;
    g.y = b.iy + dy * min_dist / dist;
  }
  return worst;
}

Bounds MakeBounds(const CellDef& cell) {
  return {ApexRadius(cell.inner), ApexRadius(cell.outer), cell.intruder_orbit_radius, 0.0, 0.5 * kIntruderDiameter};
}

// One Gauss-Seidel sweep at radius scale s; returns the largest overlap found before moving.
double RelaxSweep(std::vector<GrainPlacement>& grains, const NeighbourGrid& grid, double s, const Bounds& bounds) {
  double worst = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    GrainPlacement& a = grains[i];
    grid.ForNeighbours(a.x, a.y, [&](int j) {
      if (j <= static_cast<int>(i)) return;
      GrainPlacement& b = grains[j];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double dist = std::hypot(dx, dy);
      const double overlap = s * (a.radius + b.radius) - dist;
      if (overlap <= 0.0) return;
      worst = std::max(worst, overlap);
      // Push a little past contact so the last sweeps do not creep towards zero.
      const double push = 0.5 * (overlap + 1e-5) / std::max(dist, 1e-12);
      const double nx = dist > 0.0 ? dx : 1.0, ny = dist > 0.0 ? dy : 0.0;
      a.x -= push * nx, a.y -= push * ny;
      b.x += push * nx, b.y += push * ny;
    });
    worst = std::max(worst, ConfineToBounds(a, s * a.radius, bounds));
  }
  return worst;
}

}  // namespace

double LargestPackingOverlap(const CellDef& cell, const std::vector<GrainPlacement>& grains) {
  const Bounds bounds = MakeBounds(cell);
  double worst = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    GrainPlacement g = grains[i];
    worst = std::max(worst, ConfineToBounds(g, g.radius, bounds));
    for (std::size_t j = i + 1; j < grains.size(); ++j) {
      const double d = std::hypot(grains[j].x - g.x, grains[j].y - g.y);
      worst = std::max(worst, g.radius + grains[j].radius - d);
    }
  }
  return worst;
}

std::vector<GrainPlacement> RandomPacking(const CellDef& cell, const GrainCounts& counts, std::uint64_t seed,
                                          double tolerance, PackingReport* report) {
  const Bounds bounds = MakeBounds(cell);
  std::mt19937_64 rng(seed);
  std::vector<GrainPlacement> grains;
  grains.reserve(counts.total());
  for (int i = 0; i < counts.total(); ++i) {
    const double radius = 0.5 * (i < counts.large ? kLargeDiameter : kSmallDiameter);
    // Uniform in area over the annulus.
    const double r2_lo = bounds.r_in * bounds.r_in, r2_hi = bounds.r_out * bounds.r_out;
    const double r = std::sqrt(r2_lo + (r2_hi - r2_lo) * Uniform01(rng));
    const double angle = 2.0 * kPi * Uniform01(rng);
    grains.push_back({r * std::cos(angle), r * std::sin(angle), radius});
  }

  NeighbourGrid grid(bounds.r_out + kLargeDiameter, kLargeDiameter);
  constexpr int kGrowthSweeps = 200;
  constexpr int kMaxSweeps = 200000;
  constexpr int kStallSweeps = 5000;  // give up when this many sweeps shrink nothing: jammed
  double worst = 0.0, best = std::numeric_limits<double>::infinity();
  int sweep = 0, best_sweep = 0;
  for (; sweep < kMaxSweeps; ++sweep) {
    const double s = sweep < kGrowthSweeps ? 0.9 + 0.1 * sweep / kGrowthSweeps : 1.0;
    grid.Rebuild(grains);
    worst = RelaxSweep(grains, grid, s, bounds);
    if (s < 1.0) continue;
    if (worst < 0.1 * tolerance) break;
    if (worst < 0.9 * best) best = worst, best_sweep = sweep;
    if (sweep - best_sweep > kStallSweeps) break;
  }
  worst = LargestPackingOverlap(cell, grains);
  if (report) *report = {worst, sweep};
  if (worst > tolerance)
    throw std::runtime_error("packing: overlaps could not be relaxed below tolerance (largest " +
                             std::to_string(worst) + " d); phi is too high for this cell");
  return grains;
}

}  // namespace ss
