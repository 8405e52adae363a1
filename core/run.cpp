#include "core/run.h"

#include <box2d/box2d.h>

#include <chrono>

#include "core/stability_monitor.h"

namespace ss {

JobDef ResolveCounts(JobDef job) {
  if (job.counts.total() == 0) job.counts = CountsForPhi(job.cell, job.phi);
  return job;
}

namespace {

void Append(Series& series, const Sample& s) {
  series.step.push_back(s.step);
  series.time.push_back(s.time);
  series.theta_drive.push_back(s.theta_drive);
  series.theta_intruder.push_back(s.theta_intruder);
  series.omega_intruder.push_back(s.omega_intruder);
  series.spring_force.push_back(s.spring_force);
  series.max_overlap.push_back(s.max_overlap);
  series.contacts.push_back(s.contacts);
  series.kinetic_energy.push_back(s.kinetic_energy);
  series.intruder_radius.push_back(s.intruder_radius);
}

}  // namespace

RunLoop::RunLoop(const JobDef& job) : job_(ResolveCounts(job)), sim_(job_) {
  Record();
  if (job_.method.snapshot_interval > 0) Snapshot();
}

RunLoop::RunLoop(const JobDef& job, RunState state)
    : job_(ResolveCounts(job)), sim_(job_, state.world), wall_seconds_(state.wall_seconds) {
  out_.series = std::move(state.series);
  out_.snapshots = std::move(state.snapshots);
}

RunState RunLoop::State() const { return {sim_.Capture(), out_.series, out_.snapshots, wall_seconds_}; }

bool RunLoop::finished() const { return sim_.step() >= job_.steps || out_.status != RunStatus::kDone; }

void RunLoop::Record() {
  const Sample sample = sim_.Measure();
  Append(out_.series, sample);
  Check(sample);
}

void RunLoop::Check(const Sample& sample) {
  StabilityVerdict verdict = CheckStability(sim_, sample);
  if (verdict.what != Instability::kNone) {
    out_.status = RunStatus::kUnstable;
    out_.reason = std::move(verdict.message);
    out_.reason_code = ToString(verdict.what);
  }
}

void RunLoop::Snapshot() {
  const auto& grains = sim_.scene().grains;
  Snapshots& snapshots = out_.snapshots;
  if (snapshots.radius.empty()) {
    for (const b2Body* g : grains) snapshots.radius.push_back(g->GetFixtureList()->GetShape()->m_radius);
  }
  std::vector<float> xy;
  xy.reserve(2 * grains.size());
  for (const b2Body* g : grains) {
    xy.push_back(g->GetPosition().x);
    xy.push_back(g->GetPosition().y);
  }
  snapshots.step.push_back(sim_.step());
  snapshots.xy.push_back(std::move(xy));
}

bool RunLoop::Advance(std::int64_t until_step, const RunHooks& hooks) {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  const auto elapsed = [&] { return wall_seconds_ + std::chrono::duration<double>(Clock::now() - start).count(); };
  const MethodDef& m = job_.method;
  const std::int64_t last = std::min(until_step, job_.steps);
  const std::int64_t check_interval = CheckInterval(m);
  double next_report = elapsed() + 1.0;
  while (sim_.step() < last && out_.status == RunStatus::kDone) {
    sim_.Step();
    if (sim_.step() % m.record_interval == 0) {
      Record();
      if (hooks.progress && elapsed() >= next_report) {
        hooks.progress({sim_.step(), job_.steps, elapsed()});
        next_report = elapsed() + 1.0;
      }
    } else if (sim_.step() % check_interval == 0) {
      Check(sim_.Measure());
    }
    if (m.snapshot_interval > 0 && sim_.step() % m.snapshot_interval == 0) Snapshot();
    if (m.save_interval > 0 && sim_.step() % m.save_interval == 0 && !finished()) {
      sim_ = Simulation(job_, sim_.Capture());
      wall_seconds_ = elapsed();  // so State() carries the time spent so far
      start = Clock::now();
      if (hooks.save_point && hooks.save_point(*this)) return true;
    }
  }
  wall_seconds_ = elapsed();
  return !finished();
}

RunOutput RunLoop::TakeOutput() {
  out_.steps_done = sim_.step();
  out_.wall_seconds = wall_seconds_;
  return std::move(out_);
}

RunOutput RunJob(const JobDef& job, const RunHooks& hooks) {
  RunLoop loop(job);
  loop.Advance(loop.simulation().job().steps, hooks);
  return loop.TakeOutput();
}

}  // namespace ss
