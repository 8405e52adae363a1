// Aggregation over the seeds of one parameter point (phi, mu_d_pb, mu_s_pb): each seed is one
// independent run, so the spread between seeds gives the error bar of the point.
#pragma once

#include <vector>

#include "analysis/histogram.h"
#include "analysis/run_statistics.h"
#include "analysis/statistics.h"

namespace ss {

struct PointAggregate {
  int n_runs = 0;
  AggregateValue mean_force;      // m g
  AggregateValue force_p10;       // m g
  AggregateValue force_p90;       // m g
  AggregateValue creep_velocity;  // rad per time unit; runs without sticks are NaN, so left out
  AggregateValue waiting_time;    // time units; runs with < 2 sticks left out
  AggregateValue stuck_fraction;  // 1
  AggregateValue n_sticks;        // sticks per run
  int total_sticks = 0;           // over all runs
  int few_stick_runs = 0;         // runs with RunStatistics::few_sticks set
  // Pooled PDFs: the mean of the per-run densities over the runs that have any sample in range
  // (a run with none has an all-zero density, which would make the pool integrate to less than
  // 1); outside_fraction is the mean of the per-run fractions, NaN ones left out. All runs
  // must have identical edges. With no run contributing, the density is all zeros.
  Pdf velocity_pdf;
  Pdf force_pdf;
};

// runs are the finished runs of one point (the caller leaves out failed or unstable ones; a run
// passed in with no samples would count as zero sticks). Every run counts with equal weight, whatever its length or number of sticks; runs with few
// sticks are included (few_stick_runs and total_sticks let the caller judge, as the paper does
// with its "fewer than 20 events" notes). Throws std::invalid_argument when the runs' PDF
// edges differ. An empty runs gives n_runs = 0, NaN values and empty PDFs.
PointAggregate AggregateSeeds(const std::vector<RunStatistics>& runs);

}  // namespace ss
