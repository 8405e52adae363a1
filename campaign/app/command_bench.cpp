// stickslip bench: the product's loop against a bare loop of the same world, side by side.
//
// Both worlds are built from the same job and seed, so they follow the same trajectory and
// cost the same per step. The bare loop is Simulation::Step alone (basal friction, the spring,
// b2World::Step); the product's loop adds recording, monitors and the progress hook. They run
// alternately in chunks so that machine noise falls on both alike. --scaling and --save-points
// print the cost table against grain count and the cost of save points with checkpoints.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "campaign/app/commands.h"
#include "campaign/store/checkpoint_file.h"
#include "campaign/exec/resumable_run.h"
#include "core/run.h"

namespace ss {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

struct LoopTimes {
  double product = 0.0, bare = 0.0;
  int contacts = 0;
};

LoopTimes TimeLoops(JobDef job, long long steps, long long chunk) {
  job.steps = steps;
  RunLoop product(job);
  Simulation bare(ResolveCounts(job));
  RunHooks hooks;
  hooks.progress = [](const RunProgress&) {};
  LoopTimes t;
  for (long long done = 0; done < steps; done += chunk) {
    const long long until = std::min(steps, done + chunk);
    auto start = std::chrono::steady_clock::now();
    product.Advance(until, hooks);
    t.product += Seconds(start);
    start = std::chrono::steady_clock::now();
    while (bare.step() < until) bare.Step();
    t.bare += Seconds(start);
  }
  t.contacts = product.output().series.contacts.back();
  return t;
}

}  // namespace

// Cost against grain count (Table I's range) and velocity iterations, on the paper's cell.
int ScalingTable(long long steps) {
  std::printf("ms per step (%lld steps each, after packing), default method but velocity iterations:\n", steps);
  std::printf("%7s %7s", "phi", "grains");
  const int iterations[] = {5, 10, 30, 100};
  for (int vi : iterations) std::printf(" %9s", ("vi " + std::to_string(vi)).c_str());
  std::printf(" %9s\n", "contacts");
  for (double phi : {0.6480, 0.6998, 0.7414, 0.7724, 0.7824}) {
    JobDef job;
    job.phi = phi;
    job.steps = steps;
    job = ResolveCounts(job);
    std::printf("%7.4f %7d", phi, job.counts.total());
    int contacts = 0;
    for (int vi : iterations) {
      job.method.velocity_iterations = vi;
      Simulation sim(job);
      const auto start = std::chrono::steady_clock::now();
      while (sim.step() < steps) sim.Step();
      std::printf(" %9.3f", 1e3 * Seconds(start) / steps);
      std::fflush(stdout);
      contacts = sim.Measure().contacts;
    }
    std::printf(" %9d\n", contacts);
  }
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
    WriteCheckpoint(path, at.job(), at.State());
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
  std::printf("reference scene, %lld steps, a save point with a checkpoint every %lld steps (%lld of them)\n",
              steps, chunk, save_points);
  std::printf("without: %.3f ms/step   with: %.3f ms/step   cost per save point + checkpoint: %.1f ms\n",
              1e3 * t_plain / steps, 1e3 * t_saving / steps, 1e3 * per_save_point);
  std::printf("at the default save_interval (%lld steps, %.0f s of run time here): %.3f%% of run time\n",
              static_cast<long long>(MethodDef{}.save_interval), default_interval_seconds,
              100.0 * per_save_point / default_interval_seconds);
  return 0;
}

int BenchCommand(long long steps, long long chunk, bool scaling, bool save_points) {
  if (scaling) return ScalingTable(steps);
  if (save_points) return SavePointCost(steps, chunk);
  JobDef job;  // the reference scene: phi 0.7724, mu_d_pb 0.36, mu_s_pb 1.0
  std::printf("reference scene, phi %.4f, %lld steps per loop, alternating every %lld steps\n",
              job.phi, steps, chunk);
  std::printf("%10s %14s %14s %8s %9s\n", "vel. iter", "product ms/st", "bare ms/st", "ratio", "contacts");
  for (int iterations : {100, 10}) {
    job.method.velocity_iterations = iterations;
    const LoopTimes t = TimeLoops(job, steps, chunk);
    std::printf("%10d %14.3f %14.3f %8.4f %9d\n", iterations, 1e3 * t.product / steps,
                1e3 * t.bare / steps, t.product / t.bare, t.contacts);
  }
  return 0;
}

}  // namespace ss
