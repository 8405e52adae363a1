#include "campaign/format/state_digest.h"

#include <cstdint>
#include <vector>

#include "campaign/spec/fnv1a64.h"

namespace ss {

namespace {

// FNV-1a 64, fed value by value (never a struct's bytes, which may hold padding).
class StateHash {
 public:
  template <typename T>
  void Add(const T& value) {
    hash_.AddBytes(&value, sizeof(T));
  }
  template <typename T>
  void Add(const std::vector<T>& values) {
    Add(static_cast<std::uint64_t>(values.size()));
    for (const T& v : values) Add(v);
  }
  void Add(const BodyState& b) {
    for (float f : {b.x, b.y, b.angle, b.vx, b.vy, b.omega}) Add(f);
  }
  void Add(const ContactImpulse& c) {
    Add(c.fixture_a), Add(c.fixture_b), Add(c.points), Add(c.id[0]), Add(c.id[1]);
    Add(c.normal[0]), Add(c.tangent[0]), Add(c.normal[1]), Add(c.tangent[1]);
  }
  std::string Hex() const { return hash_.Hex(); }

 private:
  Fnv1a64 hash_;
};

}  // namespace

std::string StateDigest(const RunState& state) {
  StateHash h;
  const WorldState& w = state.world;
  h.Add(w.step), h.Add(w.theta_intruder), h.Add(w.intruder), h.Add(w.grains), h.Add(w.grain_radius);
  h.Add(w.contacts), h.Add(w.joint_impulses), h.Add(state.wall_seconds);
  const Series& s = state.series;
  h.Add(s.step), h.Add(s.time), h.Add(s.theta_drive), h.Add(s.theta_intruder), h.Add(s.omega_intruder);
  h.Add(s.spring_force), h.Add(s.max_overlap), h.Add(s.contacts), h.Add(s.kinetic_energy), h.Add(s.intruder_radius);
  h.Add(state.snapshots.step), h.Add(state.snapshots.radius), h.Add(state.snapshots.xy);
  return h.Hex();
}

}  // namespace ss
