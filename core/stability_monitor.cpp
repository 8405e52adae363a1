#include "core/stability_monitor.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ss {

std::int64_t CheckInterval(const MethodDef& method) {
  const auto by_time = static_cast<std::int64_t>(std::floor(kMaxTimeBetweenChecks / method.dt + 1e-9));
  return std::clamp<std::int64_t>(by_time, 1, method.record_interval);
}

const char* ToString(Instability what) {
  switch (what) {
    case Instability::kNone: return "none";
    case Instability::kNaN: return "nan";
    case Instability::kRadius: return "radius";
    case Instability::kEscaped: return "escaped";
    case Instability::kOverlap: return "overlap";
  }
  return "unstable";
}

StabilityVerdict CheckStability(const Simulation& sim, const Sample& sample) {
  const JobDef& job = sim.job();
  std::ostringstream why;
  if (!std::isfinite(sample.theta_intruder) || !std::isfinite(sample.omega_intruder) ||
      !std::isfinite(sample.kinetic_energy)) {
    why << "NaN or infinity in the intruder's state or the grains' energy at step " << sample.step;
    return {Instability::kNaN, why.str()};
  }
  const double radius_error = std::abs(sample.intruder_radius - job.cell.intruder_orbit_radius);
  if (!(radius_error <= job.monitor.max_radius_error)) {
    why << "intruder " << radius_error << " d off its circle (limit " << job.monitor.max_radius_error << " d) at step "
        << sample.step;
    return {Instability::kRadius, why.str()};
  }
  // Behind the triangles' bases a grain has left the channel for good.
  const double r_min = BaseRadius(job.cell.inner), r_max = BaseRadius(job.cell.outer);
  const auto& grains = sim.scene().grains;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const b2Vec2 p = grains[i]->GetPosition();
    const double r = std::hypot(p.x, p.y);
    if (!(r > r_min && r < r_max)) {
      why << "grain " << i << " outside the channel (r = " << r << " d) at step " << sample.step;
      return {Instability::kEscaped, why.str()};
    }
  }
  if (sample.max_overlap > job.monitor.max_overlap) {
    why << "overlap " << sample.max_overlap << " d above the limit " << job.monitor.max_overlap << " d at step "
        << sample.step;
    return {Instability::kOverlap, why.str()};
  }
  return {};
}

}  // namespace ss
