// stickslip bench: the product's loop against a bare loop of the same world, side by side.
//
// Both worlds are built from the same job and seed, so they follow the same trajectory and
// cost the same per step. The bare loop is Simulation::Step alone (basal friction, the spring,
// b2World::Step); the product's loop adds recording, monitors and the progress hook. They run
// alternately in chunks so that machine noise falls on both alike.
#include <chrono>
#include <cstdio>

#include "campaign/commands.h"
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
  std::printf("ms per step (%lld steps each, after packing), reference method but velocity iterations:\n", steps);
  std::printf("%7s %7s", "phi", "grains");
  const int iterations[] = {10, 30, 100};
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

int BenchCommand(long long steps, long long chunk, bool scaling) {
  if (scaling) return ScalingTable(steps);
  JobDef job;  // the reference scene: phi 0.7724, mu_d_pb 0.36, mu_s_pb 1.0, paper's method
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
