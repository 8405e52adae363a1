// Small scenes for tests: seconds, not hours.
#pragma once

#include "core/job.h"
#include "core/run.h"

namespace ss::test {

// A cell about a third the paper's size, same triangles, ~150 grains at phi 0.75.
inline CellDef SmallCell() {
  CellDef cell;
  cell.inner = {4.0, 32, 0.682, true};
  cell.outer = {10.0, 80, 0.683, false};
  cell.intruder_orbit_radius = 7.0;
  return cell;
}

inline JobDef SmallJob(double phi = 0.75, std::uint64_t seed = 1, std::int64_t steps = 2000) {
  JobDef job;
  job.cell = SmallCell();
  job.phi = phi;
  job.seed = seed;
  job.steps = steps;
  job.method.velocity_iterations = 20;
  job.method.position_iterations = 10;
  return ResolveCounts(job);
}

}  // namespace ss::test
