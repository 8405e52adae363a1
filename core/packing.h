// A seeded random initial packing of the bidisperse grains in the channel.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cell.h"

namespace ss {

struct GrainPlacement {
  double x, y;    // d
  double radius;  // d
};

struct PackingReport {
  double max_overlap = 0.0;  // d, largest overlap with another grain, a wall or the intruder
  int sweeps = 0;            // relaxation sweeps used
};

// Large grains first, then small ones, in a fixed order so a seed fixes the whole scene.
// The intruder's place, on the x axis at the orbit radius, is kept free.
// Throws std::runtime_error if the overlaps cannot be brought below `tolerance`.
std::vector<GrainPlacement> RandomPacking(const CellDef& cell, const GrainCounts& counts, std::uint64_t seed,
                                          double tolerance = 1e-3, PackingReport* report = nullptr);

// Largest overlap of a placement with itself, the apex circles and the intruder's place.
double LargestPackingOverlap(const CellDef& cell, const std::vector<GrainPlacement>& grains);

}  // namespace ss
