// stickslip bench: the product's loop against a bare loop of the same world, side by side.
//
// Both worlds are built from the same job and seed, so they follow the same trajectory and
// cost the same per step. The bare loop is Simulation::Step alone (basal friction, the spring,
// b2World::Step); the product's loop adds recording, monitors and the progress hook. They run
// alternately in chunks so that machine noise falls on both alike. --scaling and --save-points
// print the cost table against grain count and the cost of save points with checkpoints.
// --state starts every method from a saved state instead of a fresh packing: a fresh packing is
// loose (about 500 contacts), a pack that has been driven for a revolution is jammed and has
// several times as many, and costs accordingly.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "campaign/app/commands.h"
#include "campaign/exec/resumable_run.h"
#include "campaign/format/build_info.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/spec/job_json.h"
#include "core/run.h"
#include "core/warm_start_state.h"

namespace ss {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// --steps and --chunk count steps of the default dt; a method at another dt runs the same time.
const double kDefaultDt = MethodDef{}.dt;

struct LoopTimes {
  double product = 0.0, bare = 0.0;  // seconds
};

// Advances both loops by `steps` from step `from`, alternating every `chunk` steps so that machine
// noise falls on both alike.
LoopTimes Alternate(RunLoop& product, Simulation& bare, long long from, long long steps, long long chunk) {
  RunHooks hooks;
  hooks.progress = [](const RunProgress&) {};
  LoopTimes t;
  for (long long done = 0; done < steps; done += chunk) {
    const long long until = from + std::min(steps, done + chunk);
    auto start = std::chrono::steady_clock::now();
    product.Advance(until, hooks);
    t.product += Seconds(start);
    start = std::chrono::steady_clock::now();
    while (bare.step() < until) bare.Step();
    t.bare += Seconds(start);
  }
  return t;
}

struct StateTiming {
  double ms_per_step = 0.0, ms_per_time_unit = 0.0, bare_ms_per_step = 0.0, ratio = 0.0;
  int contacts = 0;
  bool stable = true;
};

// One method from a saved state for `time` time units: the product's loop against a bare loop of
// the same world, alternating in chunks of about `chunk_time` time units.
StateTiming TimeFromState(const JobDef& saved_job, const RunState& saved, const MethodDef& method, double time,
                          double chunk_time) {
  JobDef job = saved_job;
  job.method = method;
  job.method.save_interval = 0;
  job.method.record_interval = std::max(1, static_cast<int>(std::lround(0.1 / method.dt)));
  RunState state = saved;
  // The same moment at this method's dt, so the drive angle goes on; the solver's memory is
  // kept where the joints are the same ones, the rest starts from zero.
  state.world.step = std::llround(saved.world.step * saved_job.method.dt / job.method.dt);
  if (!SameJoints(job.method, saved_job.method)) state.world.joint_impulses.clear();
  state.series = Series{};
  const long long steps = std::max(1LL, std::llround(time / job.method.dt));
  const long long chunk = std::max(1LL, std::llround(chunk_time / job.method.dt));
  job.steps = state.world.step + steps;
  RunLoop product(job, state);
  Simulation bare(job, state.world);
  const LoopTimes t = Alternate(product, bare, state.world.step, steps, chunk);
  return {1e3 * t.product / steps, 1e3 * t.product / time,  1e3 * t.bare / steps,
          t.product / t.bare,      bare.Measure().contacts, product.output().status == RunStatus::kDone};
}

}  // namespace

// The default method's cost against grain count (Table I's range) and dt, each pack first driven
// for `kScalingWarmUp` time units at the default (a fresh packing is looser than a running one).
constexpr double kScalingWarmUp = 50.0;  // time units

int ScalingTable(long long steps_at_reference_dt) {
  const double time = steps_at_reference_dt * kDefaultDt;
  const double dts[] = {0.001, 0.002, 0.005, 0.01};
  std::printf(
      "ms per simulated time unit, the default method at each dt, %.1f time units each, from a pack "
      "driven for %.0f:\n",
      time, kScalingWarmUp);
  std::printf("%7s %7s %9s", "phi", "grains", "contacts");
  for (double dt : dts) std::printf(" %11s", ("dt " + std::to_string(dt).substr(0, 5)).c_str());
  std::printf("\n");
  for (double phi : {0.6480, 0.6998, 0.7414, 0.7724, 0.7824}) {
    JobDef job;
    job.phi = phi;
    job.method.save_interval = 0;
    const auto warm_steps = static_cast<long long>(std::llround(kScalingWarmUp / job.method.dt));
    job.steps = warm_steps + 1;
    job = ResolveCounts(job);
    RunLoop warm(job);
    warm.Advance(warm_steps);
    const RunState state = warm.State();
    std::printf("%7.4f %7d %9zu", phi, job.counts.total(), state.world.contacts.size());
    for (double dt : dts) {
      MethodDef method = job.method;
      method.dt = dt;
      const StateTiming t = TimeFromState(job, state, method, time, time);
      std::printf(" %11.1f%s", t.ms_per_time_unit, t.stable ? "" : "*");
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  std::printf("(* went unstable)\n");
  return 0;
}

// The cost of save points with a checkpoint written at each, against the same world without
// them, alternating: the overhead per save point, and what it is at the default spacing.
int SavePointCost(long long steps, long long chunk) {
  JobDef job;
  job.steps = steps;
  job.method.save_interval = 0;
  RunLoop plain(job);
  job.method.save_interval = chunk;
  RunLoop saving(job);
  const std::string path = "/tmp/stickslip_bench_" + std::to_string(::getpid()) + ".checkpoint.h5";
  RunHooks hooks;
  hooks.save_point = [&](const RunLoop& at) {
    WriteCheckpoint(path, at.job(), at.State(), GitCommit());
    return false;
  };
  double t_plain = 0.0, t_saving = 0.0;
  long long save_points = 0;
  for (long long done = 0; done < steps; done += chunk) {
    const long long until = std::min(steps, done + chunk);
    auto start = std::chrono::steady_clock::now();
    plain.Advance(until);
    t_plain += Seconds(start);
    start = std::chrono::steady_clock::now();
    saving.Advance(until, hooks);
    t_saving += Seconds(start);
    if (until < steps) ++save_points;
  }
  RemoveCheckpoints(path);
  const double per_save_point = (t_saving - t_plain) / std::max(1LL, save_points);
  const double default_interval_seconds = t_plain / steps * MethodDef{}.save_interval;
  std::printf("reference scene, %lld steps, a save point with a checkpoint every %lld steps (%lld of them)\n", steps,
              chunk, save_points);
  std::printf("without: %.3f ms/step   with: %.3f ms/step   cost per save point + checkpoint: %.1f ms\n",
              1e3 * t_plain / steps, 1e3 * t_saving / steps, 1e3 * per_save_point);
  std::printf("at the default save_interval (%lld steps, %.0f s of run time here): %.3f%% of run time\n",
              static_cast<long long>(MethodDef{}.save_interval), default_interval_seconds,
              100.0 * per_save_point / default_interval_seconds);
  return 0;
}

// The reference job driven for `time` time units, its state written as a checkpoint. With a job
// file instead, that job's state at its first save point from `time` on: the state its campaign
// run saves there, from which `run --from` goes on exactly as that run did.
int MakeBenchState(const std::string& path, double time, const std::string& job_path) {
  JobDef job = ResolveCounts(job_path.empty() ? JobDef{} : ReadJobFile(job_path));
  auto steps = static_cast<long long>(std::llround(time / job.method.dt));
  if (job_path.empty()) {
    job.steps = steps + 1;  // a checkpoint lies before its job's end
    job.method.save_interval = 0;
  } else if (job.method.save_interval > 0) {
    steps = (steps + job.method.save_interval - 1) / job.method.save_interval * job.method.save_interval;
  }
  if (steps >= job.steps)
    throw std::runtime_error("bench --make-state: step " + std::to_string(steps) + " is not before the job's end (" +
                             std::to_string(job.steps) + " steps)");
  RunLoop loop(job);
  RunHooks hooks;
  hooks.progress = [](const RunProgress& p) {
    std::fprintf(stderr, "\rmaking the state: %lld of %lld steps", static_cast<long long>(p.step),
                 static_cast<long long>(p.total_steps));
  };
  bool saved = false;
  hooks.save_point = [&](const RunLoop& at) {
    if (at.simulation().step() < steps) return false;
    WriteCheckpoint(path, job, at.State(), GitCommit());
    return saved = true;
  };
  loop.Advance(steps, hooks);
  std::fprintf(stderr, "\n");
  if (loop.output().status != RunStatus::kDone)
    throw std::runtime_error("the run went unstable: " + loop.output().reason);
  if (!saved) WriteCheckpoint(path, job, loop.State(), GitCommit());
  // The contacts the state carries (a save point's rebuilt world has made none of its own yet).
  std::printf("%s: job %s (phi %.4f, seed %llu) after %.1f time units, %zu touching contacts, spring force %.2f m g\n",
              path.c_str(), JobId(job).c_str(), job.phi, static_cast<unsigned long long>(job.seed),
              loop.simulation().step() * job.method.dt, loop.State().world.contacts.size(),
              loop.simulation().Measure().spring_force);
  return 0;
}

// The methods a state is timed with: the paper's, today's default, and the candidates.
struct BenchMethod {
  const char* name;
  MethodDef method;
};

std::vector<BenchMethod> BenchMethods() {
  std::vector<BenchMethod> methods;
  const auto add = [&](const char* name, double dt, int vi, BasalFrictionModel basal) {
    MethodDef m;
    m.dt = dt;
    m.velocity_iterations = vi;
    m.basal_friction = basal;
    methods.push_back({name, m});
  };
  add("paper vi 100 (reference)", 0.001, 100, BasalFrictionModel::kPaper);
  add("paper vi 5 (default)", 0.001, 5, BasalFrictionModel::kPaper);
  add("paper vi 10", 0.001, 10, BasalFrictionModel::kPaper);
  add("paper dt 0.005 vi 5", 0.005, 5, BasalFrictionModel::kPaper);
  add("implicit dt 0.001 vi 5", 0.001, 5, BasalFrictionModel::kImplicit);
  add("implicit dt 0.005 vi 5", 0.005, 5, BasalFrictionModel::kImplicit);
  add("implicit dt 0.01 vi 5", 0.01, 5, BasalFrictionModel::kImplicit);
  add("implicit dt 0.01 vi 10", 0.01, 10, BasalFrictionModel::kImplicit);
  return methods;
}

// `--only NAME` names one method: its whole name or the label in its brackets ("default"). A
// substring would not do: "paper vi 10" is the start of "paper vi 100 (reference)".
bool NamesMethod(const std::string& only, const std::string& name) {
  if (only.empty() || only == name) return true;
  const std::size_t open = name.find('(');
  return open != std::string::npos && name.substr(open) == "(" + only + ")";
}

// Every method from the same saved state, for the same simulated time: ms per step and per time
// unit, product against bare loop.
int BenchFromState(const std::string& path, long long steps_at_reference_dt, long long chunk, const std::string& only) {
  const std::vector<BenchMethod> methods = BenchMethods();
  if (std::none_of(methods.begin(), methods.end(), [&](const BenchMethod& bm) { return NamesMethod(only, bm.name); })) {
    std::string names;
    for (const BenchMethod& bm : methods) names += std::string("\n  ") + bm.name;
    throw std::runtime_error("bench: no method named \"" + only + "\"; the methods:" + names);
  }
  const JobDef saved_job = ReadCheckpointJob(path);
  std::string problem;
  const auto saved = ReadCheckpoint(path, saved_job, &problem);
  if (!saved) throw std::runtime_error(problem);
  const double time = steps_at_reference_dt * kDefaultDt;
  std::printf("from %s: phi %.4f, t = %.1f, %zu touching contacts; %.1f time units per method\n", path.c_str(),
              saved_job.phi, saved->world.step * saved_job.method.dt, saved->world.contacts.size(), time);
  std::printf("%-26s %12s %12s %12s %8s %9s\n", "method", "ms/step", "ms/time unit", "bare ms/step", "ratio",
              "contacts");
  for (const BenchMethod& bm : methods) {
    if (!NamesMethod(only, bm.name)) continue;
    const StateTiming t = TimeFromState(saved_job, *saved, bm.method, time, chunk * kDefaultDt);
    std::printf("%-26s %12.3f %12.1f %12.3f %8.4f %9d%s\n", bm.name, t.ms_per_step, t.ms_per_time_unit,
                t.bare_ms_per_step, t.ratio, t.contacts, t.stable ? "" : "  (went unstable)");
    std::fflush(stdout);
  }
  return 0;
}

int BenchCommand(const BenchOptions& o) {
  if (!o.make_state_path.empty()) return MakeBenchState(o.make_state_path, o.make_state_time, o.make_state_job);
  if (!o.state_path.empty()) return BenchFromState(o.state_path, o.steps, o.chunk, o.only);
  if (o.scaling) return ScalingTable(o.steps);
  if (o.save_points) return SavePointCost(o.steps, o.chunk);
  const long long steps = o.steps, chunk = o.chunk;
  JobDef job;  // the reference scene: phi 0.7724, mu_d_pb 0.36, mu_s_pb 1.0
  std::printf("reference scene, phi %.4f, %lld steps per loop, alternating every %lld steps\n", job.phi, steps, chunk);
  std::printf("%10s %14s %14s %8s %9s\n", "vel. iter", "product ms/st", "bare ms/st", "ratio", "contacts");
  for (int iterations : {100, 10}) {
    job.method.velocity_iterations = iterations;
    job.steps = steps;
    RunLoop product(job);
    Simulation bare(ResolveCounts(job));
    const LoopTimes t = Alternate(product, bare, 0, steps, chunk);
    std::printf("%10d %14.3f %14.3f %8.4f %9d\n", iterations, 1e3 * t.product / steps, 1e3 * t.bare / steps,
                t.product / t.bare, product.output().series.contacts.back());
  }
  return 0;
}

}  // namespace ss
