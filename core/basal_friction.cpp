#include "core/basal_friction.h"

#include <cmath>

#include "core/units.h"

namespace ss {

BasalFriction MakeBasalFriction(double mu_d_pb, double mu_s_pb, double dt) {
  return {mu_d_pb, mu_s_pb * kGravity * dt};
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
    } else if (speed2 > 0.0f) {
      grain->SetLinearVelocity(b2Vec2_zero);
    }
  }
}

}  // namespace ss
