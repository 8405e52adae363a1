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
  // The seed-pooled PDFs, one rule: the PDF of all the point's samples, each run weighing alike
  // (PoolAllSamples). All runs must have identical edges.
  Pdf velocity_pdf_pooled;
  Pdf force_pdf_pooled;
  // The pool the archive's table stored first (format 1, /campaign/table/velocity_pdf and
  // force_pdf), kept unchanged for its readers: the mean of the per-run in-range densities over
  // the runs that have any sample in range, so a run whose samples all lie outside (a jam past
  // force_max) is dropped, and one partly outside counts as if it were not. Not for new readers.
  Pdf velocity_pdf;
  Pdf force_pdf;
  // The force's rise in sticks (StickRises), over every stick of every run alike: mean ratio and
  // its standard error over the sticks (NaN below 2), the median R^2 (NaN when any stick's is:
  // a stick at constant force), how many sticks. Runs whose stored analysis predates the rises
  // (RunStatistics::stick_rises_stored false) are left out and counted in runs_without_stick_rises.
  AggregateValue stick_rise;
  double stick_rise_r2_median = 0.0;
  int runs_without_stick_rises = 0;
};

// The seed-pooled PDF of all samples, each run weighing alike, whatever its length: bin i holds
// the mean over the runs of density_i * (1 - outside_fraction), so the bins integrate to the
// share in range, and outside_fraction is the mean of the runs' shares outside the range. A run
// that jammed past the range counts with all its weight outside, never dropped: the pool is what
// one would histogram from all seeds' samples (at equal lengths), the range only deciding which
// part is resolved in bins. Runs without samples (outside_fraction NaN) are left out; with none
// left the density is all zeros and outside_fraction NaN. Throws std::invalid_argument when the
// runs' edges differ.
Pdf PoolAllSamples(const std::vector<Pdf>& runs);

// runs are the finished runs of one point (the caller leaves out failed or unstable ones; a run
// passed in with no samples would count as zero sticks). Every run counts with equal weight, whatever its length or number of sticks; runs with few
// sticks are included (few_stick_runs and total_sticks let the caller judge, as the paper does
// with its "fewer than 20 events" notes). Throws std::invalid_argument when the runs' PDF
// edges differ. An empty runs gives n_runs = 0, NaN values and empty PDFs.
PointAggregate AggregateSeeds(const std::vector<RunStatistics>& runs);

}  // namespace ss
