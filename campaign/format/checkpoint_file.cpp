#include "campaign/format/checkpoint_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <stdexcept>

#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/run_file.h"
#include "campaign/format/state_digest.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/job_json.h"
#include "core/warm_start_state.h"

namespace ss {

namespace {

// 2: warm-start impulses of contacts and joints (core/warm_start.h). A format-1 checkpoint is
// refused as unknown, and its run starts over.
constexpr int kCheckpointFormat = 2;
constexpr const char* kCheckpointFormatAttr = "checkpoint_format";

// Bodies as an [n, 6] float table: x, y, angle, vx, vy, omega.
std::vector<float> Flatten(const std::vector<BodyState>& bodies) {
  std::vector<float> out;
  out.reserve(6 * bodies.size());
  for (const BodyState& b : bodies) out.insert(out.end(), {b.x, b.y, b.angle, b.vx, b.vy, b.omega});
  return out;
}

std::vector<BodyState> Unflatten(const std::vector<float>& v) {
  std::vector<BodyState> bodies(v.size() / 6);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const float* f = &v[6 * i];
    bodies[i] = {f[0], f[1], f[2], f[3], f[4], f[5]};
  }
  return bodies;
}

// Contacts as an [n, 5] int64 table (fixture_a, fixture_b, points, id0, id1) and an [n, 4] float
// table (normal0, tangent0, normal1, tangent1).
void WriteContacts(h5::Group& root, const std::vector<ContactImpulse>& contacts) {
  std::vector<std::int64_t> keys;
  std::vector<float> impulses;
  for (const ContactImpulse& c : contacts) {
    keys.insert(keys.end(), {c.fixture_a, c.fixture_b, c.points, c.id[0], c.id[1]});
    impulses.insert(impulses.end(), {c.normal[0], c.tangent[0], c.normal[1], c.tangent[1]});
  }
  root.WriteDataset("contact_keys", keys, "1", {contacts.size(), 5});
  root.WriteDataset("contact_impulses", impulses, "m d/sqrt(d/g)", {contacts.size(), 4});
}

std::vector<ContactImpulse> ReadContacts(const h5::Group& root) {
  const auto keys = root.ReadInt64s("contact_keys");
  const auto impulses = root.ReadFloats("contact_impulses");
  const std::size_t n = keys.size() / 5;
  if (keys.size() != 5 * n || impulses.size() != 4 * n) throw std::runtime_error("contact tables of unequal length");
  std::vector<ContactImpulse> contacts(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t* k = &keys[5 * i];
    const float* f = &impulses[4 * i];
    if (k[2] < 0 || k[2] > 2) throw std::runtime_error("a contact with more than two points");
    ContactImpulse& c = contacts[i];
    c.fixture_a = static_cast<std::uint32_t>(k[0]);
    c.fixture_b = static_cast<std::uint32_t>(k[1]);
    c.points = static_cast<std::int32_t>(k[2]);
    c.id[0] = static_cast<std::uint32_t>(k[3]);
    c.id[1] = static_cast<std::uint32_t>(k[4]);
    c.normal[0] = f[0];
    c.tangent[0] = f[1];
    c.normal[1] = f[2];
    c.tangent[1] = f[3];
  }
  return contacts;
}

}  // namespace

bool IsCheckpoint(const h5::Group& root) { return root.HasAttr(kCheckpointFormatAttr); }

void WriteCheckpoint(const std::string& path, const JobDef& job, const RunState& state, const std::string& builds) {
  const std::string temporary = TemporaryPathFor(path);
  WriteOrRemove(path, temporary, [&] {
    h5::File file = h5::File::Create(temporary);
    h5::Group root = file.Root();
    root.SetAttr(kCheckpointFormatAttr, kCheckpointFormat);
    root.SetAttr("job_json", CanonicalJsonText(job));
    root.SetAttr("builds", builds);
    root.SetAttr("step", state.world.step);
    root.SetAttr("theta_intruder", state.world.theta_intruder);
    root.SetAttr("wall_seconds", state.wall_seconds);
    root.SetAttr("state_digest", StateDigest(state));
    root.WriteDataset("intruder", Flatten({state.world.intruder}), "d, rad, d/sqrt(d/g), rad/sqrt(d/g)", {1, 6});
    root.WriteDataset("grains", Flatten(state.world.grains), "d, rad, d/sqrt(d/g), rad/sqrt(d/g)",
                      {state.world.grains.size(), 6});
    root.WriteDataset("grain_radius", state.world.grain_radius, "d");
    WriteContacts(root, state.world.contacts);
    root.WriteDataset("joint_impulses", state.world.joint_impulses, "m d/sqrt(d/g)");
    WriteSeriesGroup(root, state.series);
    WriteSnapshotsGroup(root, state.snapshots);
    file.Close();
    // Keep the last good checkpoint as .prev until the new one is whole. A hard link, not a
    // rename, so <path> names a whole checkpoint throughout, for readers beside the campaign.
    if (FileExists(path)) {
      const std::string prev = path + ".prev";
      std::remove(prev.c_str());
      if (::link(path.c_str(), prev.c_str()) != 0) std::rename(path.c_str(), prev.c_str());  // no hard links here
    }
    CommitFile(temporary, path);
  });
}

JobDef ReadCheckpointJob(const std::string& path) {
  if (!h5::IsReadableHdf5(path)) throw std::runtime_error(path + " is not a readable checkpoint");
  h5::File file = h5::File::OpenReadOnly(path);
  return JobFromJsonText(file.Root().GetAttrString("job_json"));
}

std::string ReadCheckpointBuilds(const std::string& path) {
  h5::File file = h5::File::OpenReadOnly(path);
  const h5::Group root = file.Root();
  return root.HasAttr("builds") ? root.GetAttrString("builds") : "unrecorded";
}

std::optional<CheckpointProgress> ReadCheckpointProgress(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  try {
    h5::File file = h5::File::OpenReadOnly(path);
    const h5::Group root = file.Root();
    CheckpointProgress progress;
    progress.step = root.GetAttrInt("step");
    progress.steps = JobFromJsonText(root.GetAttrString("job_json")).steps;
    progress.age_seconds = std::difftime(std::time(nullptr), st.st_mtime);
    return progress;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<RunState> ReadCheckpoint(const std::string& path, const JobDef& job, std::string* problem) {
  problem->clear();
  if (!FileExists(path)) return std::nullopt;
  if (!h5::IsReadableHdf5(path)) {
    *problem = path + " is damaged or truncated";
    return std::nullopt;
  }
  try {
    h5::File file = h5::File::OpenReadOnly(path);
    h5::Group root = file.Root();
    if (const auto found = root.GetAttrInt(kCheckpointFormatAttr); found != kCheckpointFormat) {
      *problem = path + " has checkpoint_format " + std::to_string(found) +
                 "; this stickslip reads checkpoint_format " + std::to_string(kCheckpointFormat) +
                 " (campaign/format/layout.json)";
      return std::nullopt;
    }
    if (root.GetAttrString("job_json") != CanonicalJsonText(job)) {
      *problem = path + " belongs to another job";
      return std::nullopt;
    }
    RunState state;
    state.world.step = root.GetAttrInt("step");
    state.world.theta_intruder = root.GetAttrDouble("theta_intruder");
    state.wall_seconds = root.GetAttrDouble("wall_seconds");
    const auto intruder = Unflatten(root.ReadFloats("intruder"));
    state.world.grains = Unflatten(root.ReadFloats("grains"));
    state.world.grain_radius = root.ReadDoubles("grain_radius");
    state.world.contacts = ReadContacts(root);
    state.world.joint_impulses = root.ReadFloats("joint_impulses");
    state.series = ReadSeriesGroup(root);
    state.snapshots = ReadSnapshotsGroup(root);
    const std::size_t n = static_cast<std::size_t>(job.counts.total());
    if (intruder.size() != 1 || state.world.grains.size() != n || state.world.grain_radius.size() != n ||
        state.world.joint_impulses.size() != JointStateSize(job.method, n) || state.series.step.empty() ||
        state.series.step.back() > state.world.step || state.world.step <= 0 || state.world.step >= job.steps) {
      *problem = path + " is inconsistent with its job";
      return std::nullopt;
    }
    state.world.intruder = intruder[0];
    // Checkpoints written before the digest have none; they are checked as before.
    if (root.HasAttr("state_digest") && root.GetAttrString("state_digest") != StateDigest(state)) {
      *problem = path + " does not match its state digest (damaged)";
      return std::nullopt;
    }
    return state;
  } catch (const std::exception& e) {
    *problem = path + ": " + e.what();
    return std::nullopt;
  }
}

}  // namespace ss
