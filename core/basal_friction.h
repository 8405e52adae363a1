// Friction between the grains and the base. No rotational friction with the base in either model.
//
// The paper's model (Sec. III A), BasalFrictionModel::kPaper: before each step, a grain faster
// than v' feels F = -mu_d_pb m g v/|v| at its centre; a slower one is stopped. Static friction
// enters only through v' = mu_s_pb g dt: a grain at rest moves again only if one step of the other
// forces gives it more than v'. During the contact solve a stopped grain is a free mass, and a
// grain pushed by less than mu_s m g still creeps at up to v': both effects grow with dt.
//
// The implicit model, BasalFrictionModel::kImplicit: a b2FrictionJoint from each grain's centre
// to the static base, solved inside the same iterations as the contacts. Its limit is Coulomb's:
// mu_s_pb m g for a grain at rest, mu_d_pb m g for a sliding one. "At rest" means the joint held
// the grain in the previous step: its impulse stayed below the limit, so the grain ended the step
// at rest on the base. Where the last limit was zero (mu_d_pb 0), nothing can be held, and a
// grain slower than mu_s_pb g dt, what static friction can stop within one step, counts as at
// rest (so a grain on a base with mu_d_pb 0 still comes to rest, as in the paper's model). No
// arrest, no creep below mu_s m g. The limit in force is part of the state a save point carries.
#pragma once

#include <vector>

class b2Body;  // named, not included: simulation.h holds a BasalFriction (core/scene.h says why)
class b2FrictionJoint;

namespace ss {

struct BasalFriction {
  double mu_d;         // dynamic coefficient mu_d_pb
  double mu_s;         // static coefficient mu_s_pb
  double v_threshold;  // v' = mu_s_pb g dt, d per time unit
  bool stop_spin;      // kPaper: a stopped grain's angular velocity is zeroed too
};

BasalFriction MakeBasalFriction(double mu_d_pb, double mu_s_pb, double dt, bool stop_spin = false);

// kPaper: call once before every b2World::Step. `mass` holds each grain's mass (m).
void ApplyBasalFriction(const BasalFriction& friction, const std::vector<b2Body*>& grains,
                        const std::vector<double>& mass);

// kImplicit: call once before every b2World::Step; joints[i] holds grains[i] to the base.
void SetBasalFrictionLimits(const BasalFriction& friction, const std::vector<b2FrictionJoint*>& joints,
                            const std::vector<b2Body*>& grains, const std::vector<double>& mass, float inv_dt);

}  // namespace ss
