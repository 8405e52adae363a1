#include "campaign/format/point_table.h"

#include <limits>
#include <stdexcept>

#include "analysis/histogram.h"
#include "analysis/seed_aggregate.h"
#include "campaign/format/run_file.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/parameter_point.h"

namespace ss {

std::string PointTableRunsHash(const std::map<std::string, RunStatus>& status) {
  std::string text;
  for (const auto& [id, s] : status) text += id + " " + ToString(s) + "\n";
  return Fnv1a64Hex(text);
}

namespace {

struct Column {
  std::string name, unit;
  std::vector<double> values;
};

// A pooled PDF's rows, [points, bins]: NaN for a point without a done run.
struct PdfColumn {
  std::vector<double> edges, rows;
  std::vector<double> outside;  // per point, the pool's outside_fraction
  void Add(const Pdf& pooled) {
    const std::size_t bins = edges.size() - 1;
    outside.push_back(pooled.density.empty() ? std::numeric_limits<double>::quiet_NaN() : pooled.outside_fraction);
    if (pooled.density.empty()) {
      rows.insert(rows.end(), bins, std::numeric_limits<double>::quiet_NaN());
    } else if (pooled.density.size() == bins && pooled.edges == edges) {
      rows.insert(rows.end(), pooled.density.begin(), pooled.density.end());
    } else {
      throw std::runtime_error("archive table: a run's PDF bins differ from the campaign's analysis settings");
    }
  }
};

}  // namespace

void WritePointTable(h5::Group& campaign, const SweepDef& sweep, const std::map<std::string, RunStatus>& status,
                     const std::map<std::string, RunStatistics>& stats) {
  // One row per parameter point with at least one finished run, in sweep order.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const JobDef*>> jobs_of;
  for (const JobDef& job : sweep.jobs) {
    const std::string point = PointId(job);
    if (!jobs_of.count(point)) order.push_back(point);
    jobs_of[point].push_back(&job);
  }
  std::vector<Column> cols = {
      {"phi", "1", {}},
      {"mu_d_pb", "1", {}},
      {"mu_s_pb", "1", {}},
      {"dt", "sqrt(d/g)", {}},
      {"velocity_iterations", "1", {}},
      {"position_iterations", "1", {}},
      {"steps", "step", {}},
      {"n_seeds", "1", {}},
      {"n_done", "1", {}},
      {"n_unstable", "1", {}},
      {"n_failed", "1", {}},
      {"mean_force", "m g", {}},
      {"mean_force_se", "m g", {}},
      {"force_p10", "m g", {}},
      {"force_p90", "m g", {}},
      {"creep_velocity", "rad/sqrt(d/g)", {}},
      {"creep_velocity_se", "rad/sqrt(d/g)", {}},
      {"waiting_time", "sqrt(d/g)", {}},
      {"waiting_time_se", "sqrt(d/g)", {}},
      {"stuck_fraction", "1", {}},
      {"stuck_fraction_se", "1", {}},
      {"total_sticks", "1", {}},
      {"few_stick_runs", "1", {}},
      // Added after format 1's first table, after its columns (readers of it find them unchanged).
      {"force_p10_se", "m g", {}},
      {"force_p90_se", "m g", {}},
      {"stick_rise", "1", {}},
      {"stick_rise_se", "1", {}},
      {"stick_rise_sticks", "1", {}},
      {"stick_rise_r2_median", "1", {}},
      {"runs_without_stick_rises", "1", {}},
      // Then the runs behind each seed mean (AggregateValue::n): creep and waiting time leave out
      // runs with too few sticks, so a statistic's count can be below n_done.
      {"mean_force_n", "1", {}},
      {"force_p10_n", "1", {}},
      {"force_p90_n", "1", {}},
      {"creep_velocity_n", "1", {}},
      {"waiting_time_n", "1", {}},
      {"stuck_fraction_n", "1", {}}};
  const AnalysisDef& def = sweep.analysis;
  PdfColumn velocity{NormalizedHistogram({}, def.velocity_bins, def.velocity_min, def.velocity_max).edges, {}, {}};
  PdfColumn force{NormalizedHistogram({}, def.force_bins, def.force_min, def.force_max).edges, {}, {}};
  PdfColumn velocity_pooled{velocity.edges, {}, {}}, force_pooled{force.edges, {}, {}};
  std::vector<std::string> point_ids, point_texts;
  for (const std::string& point : order) {
    std::vector<RunStatistics> done;
    int unstable = 0, failed = 0;
    for (const JobDef* job : jobs_of[point]) {
      const std::string id = JobId(*job);
      auto found = status.find(id);
      if (found == status.end()) continue;
      if (found->second == RunStatus::kDone)
        done.push_back(stats.at(id));
      else if (found->second == RunStatus::kUnstable)
        ++unstable;
      else
        ++failed;
    }
    if (done.empty() && unstable + failed == 0) continue;
    const JobDef& job = *jobs_of[point].front();
    const PointAggregate a = AggregateSeeds(done);
    const double row[] = {job.phi,
                          job.mu_d_pb,
                          job.mu_s_pb,
                          job.method.dt,
                          double(job.method.velocity_iterations),
                          double(job.method.position_iterations),
                          double(job.steps),
                          double(jobs_of[point].size()),
                          double(done.size()),
                          double(unstable),
                          double(failed),
                          a.mean_force.mean,
                          a.mean_force.se,
                          a.force_p10.mean,
                          a.force_p90.mean,
                          a.creep_velocity.mean,
                          a.creep_velocity.se,
                          a.waiting_time.mean,
                          a.waiting_time.se,
                          a.stuck_fraction.mean,
                          a.stuck_fraction.se,
                          double(a.total_sticks),
                          double(a.few_stick_runs),
                          a.force_p10.se,
                          a.force_p90.se,
                          a.stick_rise.mean,
                          a.stick_rise.se,
                          double(a.stick_rise.n),
                          a.stick_rise_r2_median,
                          double(a.runs_without_stick_rises),
                          double(a.mean_force.n),
                          double(a.force_p10.n),
                          double(a.force_p90.n),
                          double(a.creep_velocity.n),
                          double(a.waiting_time.n),
                          double(a.stuck_fraction.n)};
    static_assert(sizeof row / sizeof row[0] == 36, "one value per column");
    for (std::size_t c = 0; c < cols.size(); ++c) cols[c].values.push_back(row[c]);
    point_ids.push_back(point);
    point_texts.push_back(PointJsonText(job));
    velocity.Add(a.velocity_pdf);
    force.Add(a.force_pdf);
    velocity_pooled.Add(a.velocity_pdf_pooled);
    force_pooled.Add(a.force_pdf_pooled);
  }
  if (campaign.Has("table")) campaign.Remove("table");
  h5::Group table = campaign.CreateGroup("table");
  for (const Column& c : cols) table.WriteDataset(c.name, c.values, c.unit);
  table.WriteDataset("point_id", point_ids, "1");
  table.WriteDataset("point_json", point_texts, "1");
  const std::uint64_t rows = point_ids.size();
  table.WriteDataset("velocity_pdf", velocity.rows, "sqrt(d/g)/rad", {rows, velocity.edges.size() - 1});
  table.WriteDataset("velocity_pdf_edges", velocity.edges, "rad/sqrt(d/g)");
  table.WriteDataset("force_pdf", force.rows, "1/(m g)", {rows, force.edges.size() - 1});
  table.WriteDataset("force_pdf_edges", force.edges, "m g");
  // The one pooling rule (PoolAllSamples): the bins of all samples, and the share outside them.
  table.WriteDataset("velocity_pdf_pooled", velocity_pooled.rows, "sqrt(d/g)/rad", {rows, velocity.edges.size() - 1});
  table.WriteDataset("velocity_pdf_pooled_outside", velocity_pooled.outside, "1");
  table.WriteDataset("force_pdf_pooled", force_pooled.rows, "1/(m g)", {rows, force.edges.size() - 1});
  table.WriteDataset("force_pdf_pooled_outside", force_pooled.outside, "1");
  table.SetAttr("runs_hash", PointTableRunsHash(status));
  WriteContentDigest(campaign);  // the table and the planned jobs, checked as the runs are
}

}  // namespace ss
