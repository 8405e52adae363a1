#include "analysis/seed_aggregate.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace ss {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

AggregateValue Over(const std::vector<RunStatistics>& runs, const std::function<double(const RunStatistics&)>& value) {
  std::vector<double> v;
  v.reserve(runs.size());
  for (const RunStatistics& r : runs) v.push_back(value(r));
  return Aggregate(v);
}

Pdf Pool(const std::vector<RunStatistics>& runs, const Pdf RunStatistics::*member, const char* name) {
  Pdf pooled;
  pooled.outside_fraction = kNaN;
  if (runs.empty()) return pooled;
  pooled.edges = (runs.front().*member).edges;
  pooled.density.assign(pooled.edges.empty() ? 0 : pooled.edges.size() - 1, 0.0);
  int contributing = 0;
  std::vector<double> outside;
  for (const RunStatistics& r : runs) {
    const Pdf& p = r.*member;
    if (p.edges != pooled.edges || p.density.size() != pooled.density.size()) {
      throw std::invalid_argument(std::string("AggregateSeeds: runs have different ") + name + " edges");
    }
    outside.push_back(p.outside_fraction);
    bool any = false;
    for (double d : p.density) any = any || d > 0.0;
    if (!any) continue;
    for (std::size_t i = 0; i < p.density.size(); ++i) pooled.density[i] += p.density[i];
    ++contributing;
  }
  if (contributing > 0) {
    for (double& d : pooled.density) d /= contributing;
  }
  pooled.outside_fraction = Aggregate(outside).mean;
  return pooled;
}

// All sticks' rises of the runs that have them stored.
void AddStickRises(const std::vector<RunStatistics>& runs, PointAggregate& p) {
  std::vector<double> ratios, r2;
  for (const RunStatistics& r : runs) {
    if (!r.stick_rises_stored) {
      ++p.runs_without_stick_rises;
      continue;
    }
    for (const StickRise& s : r.stick_rises) {
      ratios.push_back(s.ratio);
      r2.push_back(s.r2);
    }
  }
  p.stick_rise = Aggregate(ratios);
  p.stick_rise_r2_median = Percentile(r2, 50.0);
}

}  // namespace

Pdf PoolAllSamples(const std::vector<Pdf>& runs) {
  Pdf pooled;
  pooled.outside_fraction = kNaN;
  if (runs.empty()) return pooled;
  pooled.edges = runs.front().edges;
  pooled.density.assign(pooled.edges.empty() ? 0 : pooled.edges.size() - 1, 0.0);
  int counted = 0;
  double outside = 0.0;
  for (const Pdf& p : runs) {
    if (p.edges != pooled.edges || p.density.size() != pooled.density.size())
      throw std::invalid_argument("PoolAllSamples: runs have different edges");
    if (std::isnan(p.outside_fraction)) continue;  // no samples
    const double inside = 1.0 - p.outside_fraction;
    for (std::size_t i = 0; i < p.density.size(); ++i) pooled.density[i] += p.density[i] * inside;
    outside += p.outside_fraction;
    ++counted;
  }
  if (counted == 0) return pooled;
  for (double& d : pooled.density) d /= counted;
  pooled.outside_fraction = outside / counted;
  return pooled;
}

PointAggregate AggregateSeeds(const std::vector<RunStatistics>& runs) {
  PointAggregate p;
  p.n_runs = static_cast<int>(runs.size());
  p.mean_force = Over(runs, [](const RunStatistics& r) { return r.mean_force; });
  p.force_p10 = Over(runs, [](const RunStatistics& r) { return r.force_p10; });
  p.force_p90 = Over(runs, [](const RunStatistics& r) { return r.force_p90; });
  p.creep_velocity = Over(runs, [](const RunStatistics& r) { return r.creep_velocity; });
  p.waiting_time = Over(runs, [](const RunStatistics& r) { return r.waiting_time; });
  p.stuck_fraction = Over(runs, [](const RunStatistics& r) { return r.stuck_fraction; });
  p.n_sticks = Over(runs, [](const RunStatistics& r) { return static_cast<double>(r.n_sticks); });
  for (const RunStatistics& r : runs) {
    p.total_sticks += r.n_sticks;
    p.few_stick_runs += r.few_sticks ? 1 : 0;
  }
  p.velocity_pdf = Pool(runs, &RunStatistics::velocity_pdf, "velocity_pdf");
  p.force_pdf = Pool(runs, &RunStatistics::force_pdf, "force_pdf");
  std::vector<Pdf> velocity, force;
  for (const RunStatistics& r : runs) {
    velocity.push_back(r.velocity_pdf);
    force.push_back(r.force_pdf);
  }
  p.velocity_pdf_pooled = PoolAllSamples(velocity);
  p.force_pdf_pooled = PoolAllSamples(force);
  AddStickRises(runs, p);
  return p;
}

}  // namespace ss
