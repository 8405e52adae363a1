#include "core/basal_friction.h"

#include <box2d/box2d.h>

#include <cmath>

#include "core/units.h"

namespace ss {

BasalFriction MakeBasalFriction(double mu_d_pb, double mu_s_pb, double dt, bool stop_spin) {
  return {mu_d_pb, mu_s_pb, mu_s_pb * kGravity * dt, stop_spin};
}

void ApplyBasalFriction(const BasalFriction& friction, const std::vector<b2Body*>& grains,
                        const std::vector<double>& mass) {
  const float threshold2 = static_cast<float>(friction.v_threshold * friction.v_threshold);
  for (std::size_t i = 0; i < grains.size(); ++i) {
    b2Body* grain = grains[i];
    const b2Vec2 v = grain->GetLinearVelocity();
    const float speed2 = v.LengthSquared();
    if (speed2 > threshold2) {
      const float scale = static_cast<float>(-friction.mu_d * mass[i] * kGravity) / std::sqrt(speed2);
      grain->ApplyForceToCenter(scale * v, false);
    } else {
      if (speed2 > 0.0f) grain->SetLinearVelocity(b2Vec2_zero);
      // A zero spin wakes nothing (b2Body::SetAngularVelocity), so a sleeping grain stays asleep.
      if (friction.stop_spin) grain->SetAngularVelocity(0.0f);
    }
  }
}

void SetBasalFrictionLimits(const BasalFriction& friction, const std::vector<b2FrictionJoint*>& joints,
                            const std::vector<b2Body*>& grains, const std::vector<double>& mass, float inv_dt) {
  // A saturated joint's impulse sits on its limit to float round-off; 1e-3 keeps that apart
  // from a joint that held its grain.
  constexpr float kHeldBelow = 1.0f - 1e-3f;
  const float threshold2 = static_cast<float>(friction.v_threshold * friction.v_threshold);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    b2FrictionJoint* joint = joints[i];
    const float last_limit = joint->GetMaxForce();
    // A zero limit (mu_d_pb 0, or a new joint) holds nothing, so there speed alone says "at rest".
    const bool at_rest = last_limit > 0.0f ? joint->GetReactionForce(inv_dt).Length() < kHeldBelow * last_limit
                                           : grains[i]->GetLinearVelocity().LengthSquared() <= threshold2;
    const double mu = at_rest ? friction.mu_s : friction.mu_d;
    joint->SetMaxForce(static_cast<float>(mu * mass[i] * kGravity));
  }
}

}  // namespace ss
