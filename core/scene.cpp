#include "core/scene.h"

#include <box2d/box2d.h>

#include <cmath>

#include "core/units.h"
#include "core/warm_start.h"

namespace ss {

Scene::Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

FixtureFriction FixtureFrictionForTableII(FrictionMixing mixing) {
  const double grain = kFrictionGrainGrain;
  if (mixing == FrictionMixing::kFixtures) return {grain, kFrictionGrainWall, kFrictionGrainIntruder};
  return {grain, kFrictionGrainWall * kFrictionGrainWall / grain,
          kFrictionGrainIntruder * kFrictionGrainIntruder / grain};
}

namespace {

void SetContactMaterial(b2FixtureDef& def, double friction, const MethodDef& method, std::uint32_t index) {
  def.userData.pointer = index;
  def.friction = static_cast<float>(friction);
  def.restitution = static_cast<float>(kRestitution);
  def.restitutionThreshold = static_cast<float>(method.restitution_threshold);
}

void AddRing(b2Body* walls, const TriangleRing& ring, const MethodDef& method, double friction,
             std::uint32_t& next_index) {
  const double base = BaseRadius(ring), apex = ApexRadius(ring);
  for (int i = 0; i < ring.count; ++i) {
    const double a = 2.0 * kPi * i / ring.count;
    const double ux = std::cos(a), uy = std::sin(a);  // radial
    const double tx = -uy, ty = ux;                   // tangential
    const double h = 0.5 * ring.side;
    b2Vec2 v[3] = {
        {static_cast<float>(base * ux - h * tx), static_cast<float>(base * uy - h * ty)},
        {static_cast<float>(base * ux + h * tx), static_cast<float>(base * uy + h * ty)},
        {static_cast<float>(apex * ux), static_cast<float>(apex * uy)},
    };
    b2PolygonShape triangle;
    triangle.Set(v, 3);
    b2FixtureDef def;
    def.shape = &triangle;
    SetContactMaterial(def, friction, method, next_index++);
    walls->CreateFixture(&def);
  }
}

b2Body* AddDisk(b2World& world, const BodyState& state, double radius, double mass, double friction,
                const MethodDef& method, bool fixed_rotation, bool bullet, std::uint32_t index) {
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position.Set(state.x, state.y);
  body_def.angle = state.angle;
  body_def.linearVelocity.Set(state.vx, state.vy);
  body_def.angularVelocity = state.omega;
  body_def.allowSleep = method.sleeping;
  body_def.bullet = bullet;
  body_def.fixedRotation = fixed_rotation;
  b2Body* body = world.CreateBody(&body_def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(radius);
  b2FixtureDef def;
  def.shape = &circle;
  def.density = static_cast<float>(mass / (kPi * radius * radius));
  SetContactMaterial(def, friction, method, index);
  body->CreateFixture(&def);
  return body;
}

}  // namespace

BodyState CaptureBody(const b2Body* body) {
  const b2Vec2 p = body->GetPosition(), v = body->GetLinearVelocity();
  return {p.x, p.y, body->GetAngle(), v.x, v.y, body->GetAngularVelocity()};
}

Scene BuildScene(const JobDef& job, const std::vector<GrainPlacement>& grains) {
  BodyState intruder;
  intruder.x = static_cast<float>(job.cell.intruder_orbit_radius);
  std::vector<BodyState> states(grains.size());
  std::vector<double> radius(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    states[i].x = static_cast<float>(grains[i].x);
    states[i].y = static_cast<float>(grains[i].y);
    radius[i] = grains[i].radius;
  }
  return BuildScene(job, intruder, states, radius);
}

Scene BuildScene(const JobDef& job, const BodyState& intruder, const std::vector<BodyState>& grains,
                 const std::vector<double>& grain_radius) {
  const MethodDef& method = job.method;
  Scene scene;
  scene.world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // g is normal to the plane
  scene.world->SetAllowSleeping(method.sleeping);
  scene.world->SetContinuousPhysics(method.continuous);
  PrimeTimeStep(*scene.world, static_cast<float>(method.dt));  // warm_start.h says why

  const FixtureFriction friction = FixtureFrictionForTableII(method.friction_mixing);
  std::uint32_t fixture_index = 0;
  b2BodyDef static_def;
  scene.walls = scene.world->CreateBody(&static_def);
  AddRing(scene.walls, job.cell.inner, method, friction.wall, fixture_index);
  AddRing(scene.walls, job.cell.outer, method, friction.wall, fixture_index);
  scene.anchor = scene.world->CreateBody(&static_def);

  // By default the intruder does not spin: in the experiment it is a rod fixed to the pusher arm.
  scene.intruder = AddDisk(*scene.world, intruder, 0.5 * kIntruderDiameter, kIntruderMass, friction.intruder, method,
                           method.intruder_spin == IntruderSpin::kFixed, false, fixture_index++);
  if (method.intruder_hold == IntruderHold::kJoint) {
    b2DistanceJointDef joint;
    joint.bodyA = scene.anchor;
    joint.bodyB = scene.intruder;
    joint.localAnchorA.SetZero();
    joint.localAnchorB.SetZero();
    joint.length = joint.minLength = joint.maxLength = static_cast<float>(job.cell.intruder_orbit_radius);
    joint.stiffness = 0.0f;  // rigid
    scene.hold_joint = static_cast<b2DistanceJoint*>(scene.world->CreateJoint(&joint));
  }

  scene.grains.reserve(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double r = grain_radius[i];
    scene.grains.push_back(AddDisk(*scene.world, grains[i], r, kGrainDensity * kPi * r * r, friction.grain, method,
                                   false, method.bullets, fixture_index++));
    scene.grain_mass.push_back(scene.grains.back()->GetMass());
  }
  if (method.basal_friction == BasalFrictionModel::kImplicit) {
    // The force limit is set before every step (core/basal_friction.h); the torque limit stays 0:
    // the paper has no rotational friction with the base.
    for (b2Body* grain : scene.grains) {
      b2FrictionJointDef def;
      def.bodyA = scene.anchor;
      def.bodyB = grain;
      def.localAnchorA.SetZero();  // A is static: its anchor enters neither mass nor velocity
      def.localAnchorB.SetZero();  // at the grain's centre, so friction exerts no torque
      def.maxForce = 0.0f;
      def.maxTorque = 0.0f;
      scene.basal_joints.push_back(static_cast<b2FrictionJoint*>(scene.world->CreateJoint(&def)));
    }
  }
  return scene;
}

}  // namespace ss
