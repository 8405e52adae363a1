#include "core/simulation.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "core/torsion_spring.h"
#include "core/units.h"
#include "core/warm_start.h"

namespace ss {

namespace {

BasalFriction BasalFrictionOf(const JobDef& job) {
  return MakeBasalFriction(job.mu_d_pb, job.mu_s_pb, job.method.dt,
                           job.method.stopped_grain_spin == StoppedGrainSpin::kZeroed);
}

}  // namespace

Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

Simulation::Simulation(const JobDef& job) : Simulation(job, RandomPacking(job.cell, job.counts, job.seed)) {}

Simulation::Simulation(const JobDef& job, const std::vector<GrainPlacement>& grains)
    : job_(job), scene_(BuildScene(job, grains)), basal_(BasalFrictionOf(job)) {
  const b2Vec2 p = scene_.intruder->GetPosition();
  theta_intruder_ = std::atan2(p.y, p.x);
}

Simulation::Simulation(const JobDef& job, const WorldState& state)
    : job_(job),
      scene_(BuildScene(job, state.intruder, state.grains, state.grain_radius)),
      basal_(BasalFrictionOf(job)),
      step_(state.step),
      theta_intruder_(state.theta_intruder) {
  RestoreJointImpulses(scene_, state.joint_impulses);
  if (!state.contacts.empty()) {
    restorer_ = std::make_unique<ContactImpulseRestorer>(state.contacts);
    scene_.world->SetContactListener(restorer_.get());
  }
}

WorldState Simulation::Capture() const {
  WorldState state;
  state.step = step_;
  state.theta_intruder = theta_intruder_;
  state.intruder = CaptureBody(scene_.intruder);
  state.grains.reserve(scene_.grains.size());
  for (const b2Body* g : scene_.grains) {
    state.grains.push_back(CaptureBody(g));
    state.grain_radius.push_back(g->GetFixtureList()->GetShape()->m_radius);
  }
  // Before its first step a rebuilt world holds no contacts yet: it is still the saved state.
  state.contacts = restorer_ ? restorer_->contacts() : CaptureContactImpulses(*scene_.world);
  state.joint_impulses = CaptureJointImpulses(scene_);
  return state;
}

double Simulation::theta_drive() const { return DriveAngle(kDriveOmega, job_.method.dt, step_); }

double Simulation::spring_torque() const { return SpringTorque(kSpringConstant, theta_drive(), theta_intruder_); }

void Simulation::ApplyDrive() {
  b2Body* intruder = scene_.intruder;
  const b2Vec2 p = intruder->GetPosition();
  const double r = std::hypot(p.x, p.y);
  const double ux = p.x / r, uy = p.y / r;
  // Tangential pull: torque / r along the counter-clockwise tangent.
  const double pull = spring_torque() / r;
  double fx = -pull * uy, fy = pull * ux;
  if (job_.method.intruder_hold == IntruderHold::kSpring) {
    const double radial = -job_.method.radial_stiffness * (r - job_.cell.intruder_orbit_radius);
    fx += radial * ux;
    fy += radial * uy;
  }
  intruder->ApplyForceToCenter(b2Vec2(static_cast<float>(fx), static_cast<float>(fy)), true);
}

void Simulation::UpdateIntruderAngle() {
  const b2Vec2 p = scene_.intruder->GetPosition();
  double delta = std::atan2(p.y, p.x) - std::remainder(theta_intruder_, 2.0 * kPi);
  delta = std::remainder(delta, 2.0 * kPi);  // into [-pi, pi]: the intruder moves far less per step
  theta_intruder_ += delta;
}

void Simulation::Step() {
  const MethodDef& m = job_.method;
  const float dt = static_cast<float>(m.dt);
  if (m.basal_friction == BasalFrictionModel::kPaper) {
    ApplyBasalFriction(basal_, scene_.grains, scene_.grain_mass);
  } else {
    SetBasalFrictionLimits(basal_, scene_.basal_joints, scene_.grains, scene_.grain_mass, 1.0f / dt);
  }
  ApplyDrive();
  scene_.world->Step(dt, m.velocity_iterations, m.position_iterations);
  if (restorer_) {  // the rebuilt world's contacts now hold the saved impulses
    scene_.world->SetContactListener(nullptr);
    restorer_.reset();
  }
  ++step_;
  UpdateIntruderAngle();
}

Sample Simulation::Measure() const {
  Sample s{};
  s.step = step_;
  s.time = step_ * job_.method.dt;
  s.theta_drive = theta_drive();
  s.theta_intruder = theta_intruder_;
  const b2Vec2 p = scene_.intruder->GetPosition();
  const b2Vec2 v = scene_.intruder->GetLinearVelocity();
  s.intruder_radius = std::hypot(p.x, p.y);
  s.omega_intruder = (double(p.x) * v.y - double(p.y) * v.x) / (s.intruder_radius * s.intruder_radius);
  s.spring_force = spring_torque() / s.intruder_radius;

  for (const b2Contact* c = scene_.world->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    ++s.contacts;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    for (int i = 0; i < c->GetManifold()->pointCount; ++i)
      s.max_overlap = std::max(s.max_overlap, -double(wm.separations[i]));
  }
  for (const b2Body* g : scene_.grains) {
    const b2Vec2 gv = g->GetLinearVelocity();
    const double w = g->GetAngularVelocity();
    s.kinetic_energy += 0.5 * g->GetMass() * double(gv.LengthSquared()) + 0.5 * g->GetInertia() * w * w;
  }
  return s;
}

}  // namespace ss
