#include "core/warm_start.h"

#include <algorithm>
#include <stdexcept>

#include "core/scene.h"

namespace ss {

namespace {

std::uint32_t FixtureIndex(const b2Fixture* fixture) {
  // Box2D 2.4.1 declares GetUserData non-const; reading it changes nothing.
  return static_cast<std::uint32_t>(const_cast<b2Fixture*>(fixture)->GetUserData().pointer);
}

std::uint64_t PairKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// Box2D 2.4 keeps joint impulses protected and offers no setter. C++ lets a derived class name a
// protected member to form a pointer to it ([class.protected]); the pointer then reads and writes
// that member of any joint of the base type. The classes are never instantiated.
struct DistanceJointImpulses : b2DistanceJoint {
  static float b2DistanceJoint::*Member(int k) {
    return k == 0   ? &DistanceJointImpulses::m_impulse
           : k == 1 ? &DistanceJointImpulses::m_lowerImpulse
                    : &DistanceJointImpulses::m_upperImpulse;
  }
};

struct FrictionJointImpulses : b2FrictionJoint {
  static b2Vec2 b2FrictionJoint::*Linear() { return &FrictionJointImpulses::m_linearImpulse; }
  static float b2FrictionJoint::*Angular() { return &FrictionJointImpulses::m_angularImpulse; }
};

// The hold's distance joint: impulse, lower, upper. A basal friction joint: linear impulse x and
// y, angular impulse, and its limit in force (core/basal_friction.h chooses it from the last step).
constexpr std::size_t kHoldFloats = 3, kBasalFloats = 4;

}  // namespace

std::size_t JointStateSize(const Scene& scene) {
  return (scene.hold_joint ? kHoldFloats : 0) + kBasalFloats * scene.basal_joints.size();
}

std::size_t JointStateSize(const MethodDef& method, std::size_t grains) {
  return (method.intruder_hold == IntruderHold::kJoint ? kHoldFloats : 0) +
         (method.basal_friction == BasalFrictionModel::kImplicit ? kBasalFloats * grains : 0);
}

bool SameJoints(const MethodDef& a, const MethodDef& b) {
  return a.intruder_hold == b.intruder_hold && a.basal_friction == b.basal_friction;
}

std::vector<ContactImpulse> CaptureContactImpulses(const b2World& world) {
  std::vector<ContactImpulse> out;
  for (const b2Contact* c = world.GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const b2Manifold* m = c->GetManifold();
    ContactImpulse ci;
    ci.fixture_a = FixtureIndex(c->GetFixtureA());
    ci.fixture_b = FixtureIndex(c->GetFixtureB());
    ci.points = m->pointCount;
    for (int i = 0; i < m->pointCount; ++i) {
      ci.id[i] = m->points[i].id.key;
      ci.normal[i] = m->points[i].normalImpulse;
      ci.tangent[i] = m->points[i].tangentImpulse;
    }
    out.push_back(ci);
  }
  return out;
}

std::vector<float> CaptureJointImpulses(const Scene& scene) {
  std::vector<float> out;
  out.reserve(JointStateSize(scene));
  if (b2DistanceJoint* j = scene.hold_joint) {
    for (int k = 0; k < 3; ++k) out.push_back(j->*DistanceJointImpulses::Member(k));
  }
  for (b2FrictionJoint* j : scene.basal_joints) {
    const b2Vec2 linear = j->*FrictionJointImpulses::Linear();
    out.insert(out.end(), {linear.x, linear.y, j->*FrictionJointImpulses::Angular(), j->GetMaxForce()});
  }
  return out;
}

void RestoreJointImpulses(const Scene& scene, const std::vector<float>& impulses) {
  if (impulses.empty()) return;  // a state saved without them: the joints start from zero
  if (impulses.size() != JointStateSize(scene))
    throw std::invalid_argument("saved joint impulses do not match the scene's joints");
  const float* f = impulses.data();
  if (b2DistanceJoint* j = scene.hold_joint) {
    for (int k = 0; k < 3; ++k) j->*DistanceJointImpulses::Member(k) = *f++;
  }
  for (b2FrictionJoint* j : scene.basal_joints) {
    j->*FrictionJointImpulses::Linear() = b2Vec2(f[0], f[1]);
    j->*FrictionJointImpulses::Angular() = f[2];
    j->SetMaxForce(f[3]);
    f += kBasalFloats;
  }
}

void PrimeTimeStep(b2World& world, float dt) {
  if (world.GetBodyCount() != 0) throw std::logic_error("PrimeTimeStep needs a world without bodies");
  world.Step(dt, 1, 1);
}

ContactImpulseRestorer::ContactImpulseRestorer(std::vector<ContactImpulse> contacts) : contacts_(std::move(contacts)) {
  by_pair_.reserve(contacts_.size());
  for (const ContactImpulse& c : contacts_) by_pair_.emplace(PairKey(c.fixture_a, c.fixture_b), &c);
}

void ContactImpulseRestorer::PreSolve(b2Contact* contact, const b2Manifold* /*old_manifold*/) {
  const auto it = by_pair_.find(PairKey(FixtureIndex(contact->GetFixtureA()), FixtureIndex(contact->GetFixtureB())));
  if (it == by_pair_.end()) return;
  const ContactImpulse& saved = *it->second;
  b2Manifold* m = contact->GetManifold();
  for (int i = 0; i < m->pointCount; ++i) {
    for (int k = 0; k < saved.points; ++k) {
      if (saved.id[k] != m->points[i].id.key) continue;
      m->points[i].normalImpulse = saved.normal[k];
      m->points[i].tangentImpulse = saved.tangent[k];
    }
  }
}

}  // namespace ss
