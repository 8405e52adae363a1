#include "campaign/spec/job_json.h"

#include <algorithm>
#include <cmath>

#include "campaign/spec/fnv1a64.h"
#include "campaign/spec/json_text.h"
#include "campaign/spec/json_values.h"
#include "core/run.h"

namespace ss {

namespace {

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

using json = nlohmann::json;

// Reads typed fields from one JSON object, noting every problem instead of stopping at the first.
class FieldReader {
 public:
  FieldReader(const json& object, std::string prefix, std::vector<std::string>& problems)
      : object_(object), prefix_(std::move(prefix)), problems_(problems) {}

  void Number(const char* key, double& out) {
    if (const json* v = Find(key)) {
      if (v->is_number())
        out = v->get<double>();
      else
        Wrong(key, "a number");
    }
  }
  template <typename Int>
  void Integer(const char* key, Int& out) {
    if (const json* v = Find(key)) {
      if (const std::optional<Int> whole = WholeNumber<Int>(*v))
        out = *whole;
      else
        Wrong(key, "an integer (of at most " + std::to_string(std::numeric_limits<Int>::digits10) + " digits)");
    }
  }
  // One of a few names, each standing for a value of an enum; the error lists them all.
  template <typename Enum>
  void Choice(const char* key, const std::vector<std::pair<const char*, Enum>>& names, Enum& out) {
    const json* v = Find(key);
    if (!v) return;
    std::string expected;
    for (const auto& [name, value] : names) {
      if (*v == name) {
        out = value;
        return;
      }
      expected += (expected.empty() ? "\"" : " or \"") + std::string(name) + "\"";
    }
    Wrong(key, expected);
  }
  void Bool(const char* key, bool& out) {
    if (const json* v = Find(key)) {
      if (v->is_boolean())
        out = v->get<bool>();
      else
        Wrong(key, "true or false");
    }
  }
  const json* Find(const char* key) const {
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  void Wrong(const std::string& key, const std::string& expected) {
    problems_.push_back(prefix_ + key + ": expected " + expected + ", got " + Find(key.c_str())->dump());
  }
  void OnlyKeys(const std::vector<std::string>& allowed) {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool known = false;
      for (const auto& k : allowed) known = known || k == it.key();
      if (!known) problems_.push_back(prefix_ + it.key() + ": unknown key");
    }
  }

 private:
  const json& object_;
  std::string prefix_;
  std::vector<std::string>& problems_;
};

void ReadRing(const json& parent, const char* name, TriangleRing& ring, std::vector<std::string>& problems) {
  auto it = parent.find(name);
  if (it == parent.end()) return;
  const std::string prefix = std::string("cell.") + name + ".";
  if (!it->is_object()) {
    problems.push_back(prefix.substr(0, prefix.size() - 1) + ": expected an object");
    return;
  }
  FieldReader r(*it, prefix, problems);
  r.OnlyKeys({"radius", "count", "side", "placement"});
  r.Number("radius", ring.radius);
  r.Integer("count", ring.count);
  r.Number("side", ring.side);
  r.Choice<RingPlacement>("placement", {{"base", RingPlacement::kBase}, {"centre", RingPlacement::kCentre}},
                          ring.placement);
}

}  // namespace

JobError::JobError(const std::vector<std::string>& problems)
    : std::runtime_error(JoinLines(problems)), problems_(problems) {}

const std::vector<std::string>& JobKeys() {
  static const std::vector<std::string> keys = {"phi",
                                                "mu_d_pb",
                                                "mu_s_pb",
                                                "seed",
                                                "steps",
                                                "revolutions",
                                                "dt",
                                                "velocity_iterations",
                                                "position_iterations",
                                                "restitution_threshold",
                                                "sleeping",
                                                "continuous",
                                                "bullets",
                                                "intruder_hold",
                                                "radial_stiffness",
                                                "intruder_spin",
                                                "basal_friction",
                                                "stopped_grain_spin",
                                                "friction_mixing",
                                                "record_interval",
                                                "record_every",
                                                "snapshot_interval",
                                                "save_interval",
                                                "max_overlap",
                                                "max_radius_error",
                                                "n_large",
                                                "n_small",
                                                "cell"};
  return keys;
}

JobDef JobFromJson(const json& j) {
  std::vector<std::string> problems;
  if (!j.is_object()) throw JobError({"job: expected a JSON object"});
  JobDef job;
  MethodDef& m = job.method;
  FieldReader r(j, "", problems);
  r.OnlyKeys(JobKeys());
  for (const char* required : {"phi", "mu_d_pb", "mu_s_pb", "seed"})
    if (!r.Find(required)) problems.push_back(std::string(required) + ": missing");
  r.Number("phi", job.phi);
  r.Number("mu_d_pb", job.mu_d_pb);
  r.Number("mu_s_pb", job.mu_s_pb);
  if (const json* seed = r.Find("seed")) {
    if (seed->is_number_unsigned() || (seed->is_number_integer() && seed->get<std::int64_t>() >= 0))
      job.seed = seed->get<std::uint64_t>();
    else
      r.Wrong("seed", "a non-negative integer");
  }
  const bool has_steps = r.Find("steps"), has_revolutions = r.Find("revolutions");
  if (has_steps == has_revolutions) problems.push_back("steps/revolutions: give exactly one run length");
  r.Integer("steps", job.steps);
  double revolutions = 0.0;
  r.Number("revolutions", revolutions);
  if (has_revolutions && !(revolutions > 0.0)) problems.push_back("revolutions: must be > 0");
  r.Number("dt", m.dt);
  r.Integer("velocity_iterations", m.velocity_iterations);
  r.Integer("position_iterations", m.position_iterations);
  r.Number("restitution_threshold", m.restitution_threshold);
  r.Bool("sleeping", m.sleeping);
  r.Bool("continuous", m.continuous);
  r.Bool("bullets", m.bullets);
  r.Choice<IntruderHold>("intruder_hold", {{"joint", IntruderHold::kJoint}, {"spring", IntruderHold::kSpring}},
                         m.intruder_hold);
  r.Number("radial_stiffness", m.radial_stiffness);
  r.Choice<IntruderSpin>("intruder_spin", {{"fixed", IntruderSpin::kFixed}, {"free", IntruderSpin::kFree}},
                         m.intruder_spin);
  r.Choice<BasalFrictionModel>("basal_friction",
                               {{"paper", BasalFrictionModel::kPaper}, {"implicit", BasalFrictionModel::kImplicit}},
                               m.basal_friction);
  r.Choice<StoppedGrainSpin>("stopped_grain_spin",
                             {{"kept", StoppedGrainSpin::kKept}, {"zeroed", StoppedGrainSpin::kZeroed}},
                             m.stopped_grain_spin);
  r.Choice<FrictionMixing>("friction_mixing",
                           {{"pairs", FrictionMixing::kPairs}, {"fixtures", FrictionMixing::kFixtures}},
                           m.friction_mixing);
  r.Integer("record_interval", m.record_interval);
  // record_every (time units) is the interval for comparing runs at different dt; it resolves to
  // record_interval steps, like revolutions to steps, so the job's id holds only the steps.
  const bool has_record_every = r.Find("record_every");
  double record_every = 0.0;
  r.Number("record_every", record_every);
  const bool record_every_in_range = record_every > 0.0 && record_every <= 1.0e6;
  if (has_record_every && r.Find("record_interval"))
    problems.push_back("record_every/record_interval: give at most one sampling interval");
  else if (has_record_every && !record_every_in_range)
    problems.push_back("record_every: must be > 0 and at most 1e6 time units");
  r.Integer("snapshot_interval", m.snapshot_interval);
  r.Integer("save_interval", m.save_interval);
  r.Number("max_overlap", job.monitor.max_overlap);
  r.Number("max_radius_error", job.monitor.max_radius_error);
  if (r.Find("n_large") || r.Find("n_small")) {
    if (!r.Find("n_large") || !r.Find("n_small")) problems.push_back("n_large/n_small: give both or neither");
    r.Integer("n_large", job.counts.large);
    r.Integer("n_small", job.counts.small);
  }
  if (const json* cell = r.Find("cell")) {
    if (!cell->is_object()) {
      r.Wrong("cell", "an object");
    } else {
      FieldReader c(*cell, "cell.", problems);
      c.OnlyKeys({"inner", "outer", "intruder_orbit_radius"});
      ReadRing(*cell, "inner", job.cell.inner, problems);
      ReadRing(*cell, "outer", job.cell.outer, problems);
      c.Number("intruder_orbit_radius", job.cell.intruder_orbit_radius);
    }
  }
  if (has_record_every && record_every_in_range && m.dt > 0.0)
    m.record_interval = static_cast<int>(std::clamp(std::llround(record_every / m.dt), 1LL, 1000000000LL));
  if (has_revolutions && revolutions > 0.0 && m.dt > 0.0) job.steps = StepsForRevolutions(revolutions, m.dt);
  if (has_steps == has_revolutions || (has_revolutions && !(revolutions > 0.0))) job.steps = 1;  // reported
  job = ResolveCounts(job);
  // Range checks too, for every key that parsed: the user sees all problems at once.
  for (const std::string& problem : ValidateJob(job)) {
    const std::string key = problem.substr(0, problem.find(':'));
    bool seen = false;
    for (const auto& p : problems) seen = seen || p.rfind(key + ":", 0) == 0;
    if (!seen) problems.push_back(problem);
  }
  if (!problems.empty()) throw JobError(problems);
  return job;
}

JobDef JobFromJsonText(const std::string& text) { return JobFromJson(ParseJsonText(text)); }

JobDef ReadJobFile(const std::string& path) {
  json j;
  try {
    j = ParseJsonText(ReadTextFile(path));
  } catch (const JsonTextError& e) {
    throw JobError({path + ": " + e.what()});
  }
  return JobFromJson(j);
}

json CanonicalJson(const JobDef& job) {
  const MethodDef& m = job.method;
  // Keys added since the first stored campaigns appear only where they differ from what the
  // model did before they existed, so every job id stored before them still names its job.
  auto ring = [](const TriangleRing& r) {
    json j{{"radius", r.radius}, {"count", r.count}, {"side", r.side}};
    if (r.placement != RingPlacement::kBase) j["placement"] = ToString(r.placement);
    return j;
  };
  json canonical{{"phi", job.phi},
                 {"mu_d_pb", job.mu_d_pb},
                 {"mu_s_pb", job.mu_s_pb},
                 {"seed", job.seed},
                 {"steps", job.steps},
                 {"dt", m.dt},
                 {"velocity_iterations", m.velocity_iterations},
                 {"position_iterations", m.position_iterations},
                 {"restitution_threshold", m.restitution_threshold},
                 {"sleeping", m.sleeping},
                 {"continuous", m.continuous},
                 {"intruder_hold", ToString(m.intruder_hold)},
                 {"radial_stiffness", m.radial_stiffness},
                 {"intruder_spin", ToString(m.intruder_spin)},
                 {"basal_friction", ToString(m.basal_friction)},
                 {"record_interval", m.record_interval},
                 {"snapshot_interval", m.snapshot_interval},
                 {"save_interval", m.save_interval},
                 {"max_overlap", job.monitor.max_overlap},
                 {"max_radius_error", job.monitor.max_radius_error},
                 {"n_large", job.counts.large},
                 {"n_small", job.counts.small},
                 {"cell",
                  {{"inner", ring(job.cell.inner)},
                   {"outer", ring(job.cell.outer)},
                   {"intruder_orbit_radius", job.cell.intruder_orbit_radius}}}};
  if (m.bullets) canonical["bullets"] = true;
  if (m.stopped_grain_spin != StoppedGrainSpin::kKept) canonical["stopped_grain_spin"] = ToString(m.stopped_grain_spin);
  if (m.friction_mixing != FrictionMixing::kPairs) canonical["friction_mixing"] = ToString(m.friction_mixing);
  return canonical;
}

std::string Fnv1a64Hex(const std::string& text) {
  Fnv1a64 hash;
  hash.AddBytes(text.data(), text.size());
  return hash.Hex();
}

std::string CanonicalJsonText(const JobDef& job) { return CanonicalJson(job).dump(); }

std::string JobId(const JobDef& job) { return Fnv1a64Hex(CanonicalJsonText(job)); }

bool SameCell(const JobDef& a, const JobDef& b) { return CanonicalJson(a)["cell"] == CanonicalJson(b)["cell"]; }

std::vector<CanonicalScalar> CanonicalScalars(const JobDef& job) {
  std::vector<CanonicalScalar> scalars;
  const json canonical = CanonicalJson(job);
  for (auto it = canonical.begin(); it != canonical.end(); ++it) {
    const json& v = it.value();
    CanonicalScalar s;
    s.key = it.key();
    if (v.is_boolean())
      s.kind = CanonicalScalar::Kind::kFlag, s.integer = v.get<bool>() ? 1 : 0;
    else if (v.is_number_integer())
      s.kind = CanonicalScalar::Kind::kInteger, s.integer = v.get<std::int64_t>();
    else if (v.is_number())
      s.kind = CanonicalScalar::Kind::kNumber, s.number = v.get<double>();
    else if (v.is_string())
      s.kind = CanonicalScalar::Kind::kText, s.text = v.get<std::string>();
    else
      continue;
    scalars.push_back(s);
  }
  return scalars;
}

}  // namespace ss
