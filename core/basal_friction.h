// Friction between the grains and the base, the paper's model (Sec. III A):
// a grain faster than v' feels F = -mu_d_pb m g v/|v| at its centre; a slower one is stopped.
// Static friction enters only through v' = mu_s_pb g dt: a grain at rest moves again only if one
// step of the other forces gives it more than v'. No rotational friction with the base.
#pragma once

#include <vector>

#include <box2d/b2_body.h>

namespace ss {

struct BasalFriction {
  double mu_d;          // dynamic coefficient mu_d_pb
  double v_threshold;   // v' = mu_s_pb g dt, d per time unit
};

BasalFriction MakeBasalFriction(double mu_d_pb, double mu_s_pb, double dt);

// Call once before every b2World::Step. `mass` holds each grain's mass (m).
void ApplyBasalFriction(const BasalFriction& friction, const std::vector<b2Body*>& grains,
                        const std::vector<double>& mass);

}  // namespace ss
