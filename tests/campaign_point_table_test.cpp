// An archive's per-point table (campaign/format/point_table.h) stores, beside each seed mean and
// its standard error, how many runs the mean is over. The table had one count per point
// (n_done), but creep and waiting time leave out the runs with too few sticks, so a reader that
// wanted a statistic's seed-to-seed spread back from mean and se could not: the claims computed
// it again in Python from every run (issue 37).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "campaign/format/point_table.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/sweep.h"

namespace ss {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RunStatistics StatisticsOf(double force, double creep, double waiting) {
  RunStatistics r;
  r.mean_force = force;
  r.force_p10 = 0.5 * force;
  r.force_p90 = 2.0 * force;
  r.creep_velocity = creep;
  r.waiting_time = waiting;
  r.stuck_fraction = 0.01 * force;
  return r;
}

TEST(PointTable, EachStatisticCountsTheRunsBehindItsMeanNotTheDoneRuns) {
  const SweepDef sweep = ParseSweepText(R"({"name": "point_table_test", "seeds": 3,
    "defaults": {"phi": 0.75, "mu_s_pb": 0.8, "steps": 400}, "grids": [{"mu_d_pb": [0.3]}]})");
  ASSERT_EQ(sweep.jobs.size(), 3u);
  // Three done runs: the second has no sticks (no creep, no waiting time), the third one stick
  // (a creep, no waiting time).
  const double forces[] = {10.0, 12.0, 17.0};
  const RunStatistics runs[] = {StatisticsOf(10.0, 1e-4, 5.0), StatisticsOf(12.0, kNaN, kNaN),
                                StatisticsOf(17.0, 3e-4, kNaN)};
  std::map<std::string, RunStatus> status;
  std::map<std::string, RunStatistics> stats;
  for (int i = 0; i < 3; ++i) {
    status[JobId(sweep.jobs[i])] = RunStatus::kDone;
    stats[JobId(sweep.jobs[i])] = runs[i];
  }
  const fs::path path = fs::temp_directory_path() / ("stickslip_point_table_" + std::to_string(::getpid()) + ".h5");
  {
    h5::File file = h5::File::Create(path.string());
    h5::Group root = file.Root();
    h5::Group campaign = root.CreateGroup("campaign");
    WritePointTable(campaign, sweep, status, stats);
  }
  h5::File file = h5::File::OpenReadOnly(path.string());
  const h5::Group table = file.Root().OpenGroup("campaign/table");
  EXPECT_EQ(table.ReadDoubles("n_done"), std::vector<double>{3});
  for (const char* name : {"mean_force_n", "force_p10_n", "force_p90_n", "stuck_fraction_n"}) {
    EXPECT_EQ(table.ReadDoubles(name), std::vector<double>{3}) << name;
    EXPECT_EQ(table.DatasetUnit(name), "1") << name;
  }
  EXPECT_EQ(table.ReadDoubles("creep_velocity_n"), std::vector<double>{2});
  EXPECT_EQ(table.ReadDoubles("waiting_time_n"), std::vector<double>{1});
  EXPECT_TRUE(std::isnan(table.ReadDoubles("waiting_time_se")[0])) << "one run: no standard error";
  // The standard error is the sample standard deviation (n - 1 in the denominator) over sqrt(n):
  // se * sqrt(n) gives the spread back.
  const double mean = (forces[0] + forces[1] + forces[2]) / 3.0;
  double squares = 0.0;
  for (double f : forces) squares += (f - mean) * (f - mean);
  EXPECT_NEAR(table.ReadDoubles("mean_force_se")[0] * std::sqrt(3.0), std::sqrt(squares / 2.0), 1e-12);
  EXPECT_NEAR(table.ReadDoubles("creep_velocity_se")[0] * std::sqrt(2.0), std::sqrt(2.0) * 1e-4, 1e-16);
  fs::remove(path);
}

}  // namespace
}  // namespace ss
