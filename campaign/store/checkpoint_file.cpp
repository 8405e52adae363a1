#include "campaign/store/checkpoint_file.h"

#include "campaign/store/atomic_file.h"
#include "campaign/store/h5file.h"
#include "campaign/spec/job_json.h"
#include "campaign/store/run_file.h"

namespace ss {

namespace {

constexpr int kCheckpointFormat = 1;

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

}  // namespace

void WriteCheckpoint(const std::string& path, const JobDef& job, const RunState& state) {
  const std::string temporary = TemporaryPathFor(path);
  {
    h5::File file = h5::File::Create(temporary);
    h5::Group root = file.Root();
    root.SetAttr("checkpoint_format", kCheckpointFormat);
    root.SetAttr("job_json", CanonicalJson(job).dump());
    root.SetAttr("step", state.world.step);
    root.SetAttr("theta_intruder", state.world.theta_intruder);
    root.SetAttr("wall_seconds", state.wall_seconds);
    root.WriteDataset("intruder", Flatten({state.world.intruder}), "d, rad, d/sqrt(d/g), rad/sqrt(d/g)", {1, 6});
    root.WriteDataset("grains", Flatten(state.world.grains), "d, rad, d/sqrt(d/g), rad/sqrt(d/g)",
                      {state.world.grains.size(), 6});
    root.WriteDataset("grain_radius", state.world.grain_radius, "d");
    WriteSeriesGroup(root, state.series);
    WriteSnapshotsGroup(root, state.snapshots);
    file.Close();
  }
  // Keep the last good checkpoint until the new one is whole.
  if (FileExists(path)) std::rename(path.c_str(), (path + ".prev").c_str());
  CommitFile(temporary, path);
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
    if (root.GetAttrInt("checkpoint_format") != kCheckpointFormat) {
      *problem = path + " has an unknown checkpoint format";
      return std::nullopt;
    }
    if (root.GetAttrString("job_json") != CanonicalJson(job).dump()) {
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
    state.series = ReadSeriesGroup(root);
    state.snapshots = ReadSnapshotsGroup(root);
    const std::size_t n = static_cast<std::size_t>(job.counts.total());
    if (intruder.size() != 1 || state.world.grains.size() != n || state.world.grain_radius.size() != n ||
        state.series.step.empty() || state.series.step.back() > state.world.step ||
        state.world.step <= 0 || state.world.step >= job.steps) {
      *problem = path + " is inconsistent with its job";
      return std::nullopt;
    }
    state.world.intruder = intruder[0];
    return state;
  } catch (const std::exception& e) {
    *problem = path + ": " + e.what();
    return std::nullopt;
  }
}

}  // namespace ss
