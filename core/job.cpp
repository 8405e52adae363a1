#include "core/job.h"

#include <cmath>
#include <sstream>

#include "core/units.h"

namespace ss {

std::int64_t StepsForRevolutions(double revolutions, double dt) {
  return static_cast<std::int64_t>(std::llround(revolutions * 2.0 * kPi / kDriveOmega / dt));
}

const char* ToString(IntruderHold hold) { return hold == IntruderHold::kJoint ? "joint" : "spring"; }

const char* ToString(IntruderSpin spin) { return spin == IntruderSpin::kFixed ? "fixed" : "free"; }

const char* ToString(BasalFrictionModel model) { return model == BasalFrictionModel::kPaper ? "paper" : "implicit"; }

const char* ToString(StoppedGrainSpin spin) { return spin == StoppedGrainSpin::kKept ? "kept" : "zeroed"; }

const char* ToString(FrictionMixing mixing) { return mixing == FrictionMixing::kPairs ? "pairs" : "fixtures"; }

namespace {

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

// The densest packing the seeded generator is known to reach in the paper's cell is Table I's
// last row; a little headroom is allowed, far below random close packing (~0.84).
constexpr double kMaxPhi = 0.80;

std::vector<std::string> ValidateJob(const JobDef& job) {
  std::vector<std::string> errors;
  auto fail = [&errors](const std::string& key, const std::string& what) { errors.push_back(key + ": " + what); };
  const MethodDef& m = job.method;
  if (!std::isfinite(job.mu_d_pb) || job.mu_d_pb < 0.0) fail("mu_d_pb", "must be >= 0");
  if (!std::isfinite(job.mu_s_pb) || job.mu_s_pb < 0.0) fail("mu_s_pb", "must be >= 0");
  if (job.mu_d_pb > job.mu_s_pb) {
    std::ostringstream s;
    s << "mu_d_pb (" << job.mu_d_pb << ") must not exceed mu_s_pb (" << job.mu_s_pb
      << "): the velocity threshold v' = mu_s_pb g dt must stop what dynamic friction slows";
    fail("mu_d_pb", s.str());
  }
  if (job.steps <= 0) fail("steps", "run length must be positive");
  if (!Positive(m.dt)) fail("dt", "must be > 0");
  if (m.velocity_iterations <= 0) fail("velocity_iterations", "must be > 0");
  if (m.position_iterations <= 0) fail("position_iterations", "must be > 0");
  if (!std::isfinite(m.restitution_threshold) || m.restitution_threshold < 0.0)
    fail("restitution_threshold", "must be >= 0");
  if (!Positive(m.radial_stiffness)) fail("radial_stiffness", "must be > 0");
  if (m.bullets && !m.continuous)
    fail("bullets", "needs continuous true: Box2D solves a bullet's time of impact only with continuous collision on");
  if (m.stopped_grain_spin != StoppedGrainSpin::kKept && m.basal_friction != BasalFrictionModel::kPaper)
    fail("stopped_grain_spin", "applies to the paper's basal rule only (basal_friction \"paper\")");
  if (m.record_interval <= 0) fail("record_interval", "must be > 0");
  if (m.snapshot_interval < 0) fail("snapshot_interval", "must be >= 0 (0 = no snapshots)");
  if (m.save_interval < 0) fail("save_interval", "must be >= 0 (0 = no save points)");
  if (!Positive(job.monitor.max_overlap)) fail("max_overlap", "must be > 0");
  if (!Positive(job.monitor.max_radius_error)) fail("max_radius_error", "must be > 0");

  const CellDef& c = job.cell;
  for (const auto* ring : {&c.inner, &c.outer}) {
    const char* name = ring == &c.inner ? "cell.inner" : "cell.outer";
    if (!Positive(ring->radius) || !Positive(ring->side) || ring->count < 3)
      fail(name, "radius and side must be > 0 and count >= 3");
  }
  if (ApexRadius(c.inner) + kLargeDiameter >= ApexRadius(c.outer))
    fail("cell", "the channel between the rings is narrower than a large grain");
  if (c.intruder_orbit_radius - 0.5 * kIntruderDiameter <= ApexRadius(c.inner) ||
      c.intruder_orbit_radius + 0.5 * kIntruderDiameter >= ApexRadius(c.outer))
    fail("cell.intruder_orbit_radius", "the intruder must fit inside the channel");

  if (job.counts.large < 0 || job.counts.small < 0) fail("counts", "must be >= 0");
  if (!std::isfinite(job.phi) || job.phi <= 0.0) {
    fail("phi", "must be > 0");
  } else if (errors.empty()) {
    const double reached = PackingFraction(c, job.counts);
    if (reached > kMaxPhi) {
      std::ostringstream s;
      s << "packing fraction " << reached << " cannot be reached by the packing (at most " << kMaxPhi << ")";
      fail("phi", s.str());
    }
  }
  return errors;
}

}  // namespace ss
