#include "campaign/format/run_file.h"

#include <unistd.h>

#include <cmath>
#include <ctime>
#include <utility>

#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/build_info.h"
#include "campaign/format/stored_analysis.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/parameter_point.h"
#include "campaign/spec/run_outcome.h"
#include "core/units.h"

namespace ss {

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string HostName() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

void WriteFileHeader(h5::Group& root) {
  root.SetAttr("software", "stickslip");
  root.SetAttr("version", SoftwareVersion());
  root.SetAttr("git_commit", GitCommit());
  root.SetAttr("box2d_version", Box2dVersion());
  root.SetAttr("hdf5_version", h5::LibraryVersion());
  root.SetAttr("format_version", kArchiveFormatVersion);
  // What readers would otherwise copy from core/units.h (and then from each other).
  h5::Group c = root.CreateGroup("constants");
  c.WriteScalar("drive_omega", kDriveOmega, "rad/sqrt(d/g)");
  c.WriteScalar("revolution_time", kRevolutionTime, "sqrt(d/g)");
  c.WriteScalar("spring_constant", kSpringConstant, "m g d/rad");
  c.WriteScalar("intruder_mass", kIntruderMass, "m");
  c.WriteScalar("intruder_diameter", kIntruderDiameter, "d");
  c.WriteScalar("small_diameter", kSmallDiameter, "d");
  c.WriteScalar("large_diameter", kLargeDiameter, "d");
  c.WriteScalar("lab_small_diameter", kLabSmallDiameter, "m");
  c.WriteScalar("lab_gravity", kLabGravity, "m/s^2");
  c.WriteScalar("lab_torsion_constant", kLabTorsionConstant, "N m/rad");
  c.WriteScalar("lab_time_unit", kLabTimeUnit, "s");
  c.WriteScalar("lab_force_unit", kLabForceUnit, "N");
  c.WriteScalar("lab_drive_omega", kLabDriveOmega, "rad/s");
  WriteContentDigest(c);  // the figures' lab units come from here: a changed value must show
}

namespace {

void WriteJobAttributes(h5::Group& run, const JobDef& job) {
  run.SetAttr("job_json", CanonicalJsonText(job));
  // Every scalar of the canonical job as its own attribute, so h5py users filter on them directly.
  for (const CanonicalScalar& s : CanonicalScalars(job)) {
    switch (s.kind) {
      case CanonicalScalar::Kind::kFlag: run.SetAttr(s.key, static_cast<int>(s.integer)); break;
      case CanonicalScalar::Kind::kInteger: run.SetAttr(s.key, s.integer); break;
      case CanonicalScalar::Kind::kNumber: run.SetAttr(s.key, s.number); break;
      case CanonicalScalar::Kind::kText: run.SetAttr(s.key, s.text); break;
    }
  }
}

}  // namespace

void WriteSeriesGroup(h5::Group& parent, const Series& s) {
  h5::Group g = parent.CreateGroup("series");
  constexpr auto packed = h5::Storage::kCompressed;
  g.WriteDataset("step", s.step, "step", {}, packed);
  g.WriteDataset("time", s.time, "sqrt(d/g)", {}, packed);
  g.WriteDataset("theta_drive", s.theta_drive, "rad", {}, packed);
  g.WriteDataset("theta_intruder", s.theta_intruder, "rad", {}, packed);
  g.WriteDataset("omega_intruder", s.omega_intruder, "rad/sqrt(d/g)", {}, packed);
  g.WriteDataset("spring_force", s.spring_force, "m g", {}, packed);
  g.WriteDataset("max_overlap", s.max_overlap, "d", {}, packed);
  g.WriteDataset("contacts", s.contacts, "1", {}, packed);
  g.WriteDataset("kinetic_energy", s.kinetic_energy, "m g d", {}, packed);
  g.WriteDataset("intruder_radius", s.intruder_radius, "d", {}, packed);
}

Series ReadSeriesGroup(const h5::Group& parent) {
  const h5::Group g = parent.OpenGroup("series");
  Series s;
  s.step = g.ReadInt64s("step");
  s.time = g.ReadDoubles("time");
  s.theta_drive = g.ReadDoubles("theta_drive");
  s.theta_intruder = g.ReadDoubles("theta_intruder");
  s.omega_intruder = g.ReadDoubles("omega_intruder");
  s.spring_force = g.ReadDoubles("spring_force");
  s.max_overlap = g.ReadDoubles("max_overlap");
  s.contacts = g.ReadInt32s("contacts");
  s.kinetic_energy = g.ReadDoubles("kinetic_energy");
  s.intruder_radius = g.ReadDoubles("intruder_radius");
  return s;
}

void WriteSnapshotsGroup(h5::Group& parent, const Snapshots& s) {
  h5::Group g = parent.CreateGroup("snapshots");
  g.WriteDataset("step", s.step, "step");
  g.WriteDataset("radius", s.radius, "d");
  std::vector<float> xy;
  for (const auto& frame : s.xy) xy.insert(xy.end(), frame.begin(), frame.end());
  g.WriteDataset("xy", xy, "d", {s.xy.size(), s.radius.size(), 2}, h5::Storage::kCompressed);
}

Snapshots ReadSnapshotsGroup(const h5::Group& parent) {
  const h5::Group g = parent.OpenGroup("snapshots");
  Snapshots s;
  s.step = g.ReadInt64s("step");
  s.radius = g.ReadDoubles("radius");
  const std::vector<float> xy = g.ReadFloats("xy");
  const std::size_t frame = 2 * s.radius.size();
  for (std::size_t i = 0; frame > 0 && i + frame <= xy.size(); i += frame)
    s.xy.emplace_back(xy.begin() + i, xy.begin() + i + frame);
  return s;
}

h5::Group WriteRun(h5::Group& root, const JobDef& job, const RunOutput& out, const RunMeta& meta) {
  h5::Group runs = root.Has("runs") ? root.OpenGroup("runs") : root.CreateGroup("runs");
  h5::Group run = runs.CreateGroup(JobId(job));
  run.SetAttr("job_id", JobId(job));
  run.SetAttr("point_id", PointId(job));
  WriteJobAttributes(run, job);
  run.SetAttr("status", ToString(out.status));
  run.SetAttr("reason", out.reason);
  run.SetAttr("reason_code", out.reason_code);
  run.SetAttr("host", meta.host);
  run.SetAttr("rank", meta.rank);
  run.SetAttr("start_time", meta.start_time);
  run.SetAttr("end_time", meta.end_time);
  if (!meta.from_state.empty()) run.SetAttr("from_state", meta.from_state);
  // Per run, since an archive's own git_commit names only the build that wrote the archive.
  run.SetAttr("builds", meta.builds.empty() ? GitCommit() : meta.builds);
  run.SetAttr("wall_seconds", out.wall_seconds);
  run.SetAttr("steps_done", out.steps_done);
  run.SetAttr("steps_per_second", out.wall_seconds > 0 ? out.steps_done / out.wall_seconds : 0.0);
  WriteSeriesGroup(run, out.series);
  if (!out.snapshots.step.empty()) WriteSnapshotsGroup(run, out.snapshots);
  return run;
}

namespace {

// The statistics stored as attributes of analysis/, each named once, so that writing and reading
// them back cannot drift apart.
const std::pair<const char*, double RunStatistics::*> kStoredStatistics[] = {
    {"mean_force", &RunStatistics::mean_force},
    {"force_se", &RunStatistics::force_se},
    {"force_p10", &RunStatistics::force_p10},
    {"force_p90", &RunStatistics::force_p90},
    {"creep_velocity", &RunStatistics::creep_velocity},
    {"waiting_time", &RunStatistics::waiting_time},
    {"creep_velocity_se", &RunStatistics::creep_velocity_se},
    {"waiting_time_se", &RunStatistics::waiting_time_se},
    {"stuck_fraction", &RunStatistics::stuck_fraction},
    {"analysed_time", &RunStatistics::analysed_time},
};

}  // namespace

namespace {

// Per stick, per gap between sticks, per save point: one 1-D dataset per quantity, each with its
// unit, rows in the order of the events (analysis/stick_rise.h, slip_ringdown.h, stick_release.h).
template <typename Event>
void WriteColumn(h5::Group& a, const char* name, const std::vector<Event>& events, double Event::*member,
                 const char* unit) {
  std::vector<double> values;
  values.reserve(events.size());
  for (const Event& e : events) values.push_back(e.*member);
  a.WriteDataset(name, values, unit);
}

template <typename Event>
void ReadColumn(const h5::Group& a, const char* name, std::vector<Event>& events, double Event::*member) {
  const std::vector<double> values = a.ReadDoubles(name);
  events.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) events[i].*member = values[i];
}

void WriteEvents(h5::Group& a, const RunStatistics& st) {
  WriteColumn(a, "stick_rise_ratio", st.stick_rises, &StickRise::ratio, "1");
  WriteColumn(a, "stick_rise_r2", st.stick_rises, &StickRise::r2, "1");
  WriteColumn(a, "ringdown_time", st.slip_ringdowns, &SlipRingdown::ringdown, "sqrt(d/g)");
  WriteColumn(a, "ringdown_gap", st.slip_ringdowns, &SlipRingdown::gap, "sqrt(d/g)");
  WriteColumn(a, "ringdown_peak_energy", st.slip_ringdowns, &SlipRingdown::peak_energy, "m g d");
  WriteColumn(a, "ringdown_near_drive", st.slip_ringdowns, &SlipRingdown::near_drive, "1");
  const RingdownSummary s = SummarizeRingdowns(st.slip_ringdowns);
  a.SetAttr("ringdown_q1", s.ringdown_q1);
  a.SetAttr("ringdown_median", s.ringdown_median);
  a.SetAttr("ringdown_q3", s.ringdown_q3);
  a.SetAttr("ringdown_gap_q1", s.gap_q1);
  a.SetAttr("ringdown_gap_median", s.gap_median);
  a.SetAttr("ringdown_gap_q3", s.gap_q3);
  a.SetAttr("ringdown_peak_energy_median", s.peak_energy_median);
  a.SetAttr("ringdown_near_drive_share", s.near_drive);
  WriteColumn(a, "release_start", st.releases, &StickRelease::start, "sqrt(d/g)");
  WriteColumn(a, "release_time", st.releases, &StickRelease::time, "sqrt(d/g)");
  WriteColumn(a, "release_force", st.releases, &StickRelease::force, "m g");
}

// An analysis stored before the events has none of their datasets. A slim copy made by the
// Python tool kept the rises beside the analysis, as rows (ratio, R^2) of the run's stick_rise.
void ReadEvents(const h5::Group& run, const h5::Group& a, RunStatistics& st) {
  if (a.Has("stick_rise_ratio")) {
    ReadColumn(a, "stick_rise_ratio", st.stick_rises, &StickRise::ratio);
    ReadColumn(a, "stick_rise_r2", st.stick_rises, &StickRise::r2);
  } else if (run.Has("stick_rise")) {
    const std::vector<double> rows = run.ReadDoubles("stick_rise");
    for (std::size_t i = 0; i + 1 < rows.size(); i += 2) st.stick_rises.push_back({rows[i], rows[i + 1]});
  } else {
    st.stick_rises_stored = false;
  }
  if (a.Has("ringdown_time")) {
    ReadColumn(a, "ringdown_time", st.slip_ringdowns, &SlipRingdown::ringdown);
    ReadColumn(a, "ringdown_gap", st.slip_ringdowns, &SlipRingdown::gap);
    ReadColumn(a, "ringdown_peak_energy", st.slip_ringdowns, &SlipRingdown::peak_energy);
    ReadColumn(a, "ringdown_near_drive", st.slip_ringdowns, &SlipRingdown::near_drive);
  }
  if (a.Has("release_start")) {
    ReadColumn(a, "release_start", st.releases, &StickRelease::start);
    ReadColumn(a, "release_time", st.releases, &StickRelease::time);
    ReadColumn(a, "release_force", st.releases, &StickRelease::force);
  }
}

}  // namespace

void WriteAnalysis(h5::Group& run, const RunStatistics& st, const AnalysisDef& def) {
  if (run.Has("analysis")) run.Remove("analysis");
  h5::Group a = run.CreateGroup("analysis");
  a.SetAttr("n_sticks", st.n_sticks);
  for (const auto& [name, member] : kStoredStatistics) a.SetAttr(name, st.*member);
  a.SetAttr("force_se_converged", st.force_se_converged ? 1 : 0);
  a.SetAttr("few_sticks", st.few_sticks ? 1 : 0);
  a.SetAttr("analysed_samples", static_cast<std::int64_t>(st.analysed_samples));
  a.SetAttr("omega_threshold", def.omega_threshold);
  a.SetAttr("min_stick_duration", def.min_stick_duration);
  a.SetAttr("skip_revolutions", def.skip_revolutions);
  a.SetAttr("min_sticks_for_statistics", def.min_sticks_for_statistics);
  // Only when set: its absence means the recorded omega, as in every archive written before it,
  // so that re-analysing one under the defaults leaves it as it was.
  if (def.velocity_frame_interval > 0.0) a.SetAttr("velocity_frame_interval", def.velocity_frame_interval);
  std::vector<double> sticks;
  for (const Stick& s : st.sticks) sticks.insert(sticks.end(), {s.t_begin, s.t_end});
  a.WriteDataset("sticks", sticks, "sqrt(d/g)", {st.sticks.size(), 2});
  a.WriteDataset("velocity_pdf", st.velocity_pdf.density, "sqrt(d/g)/rad");
  a.WriteDataset("velocity_pdf_edges", st.velocity_pdf.edges, "rad/sqrt(d/g)");
  a.WriteDataset("force_pdf", st.force_pdf.density, "1/(m g)");
  a.WriteDataset("force_pdf_edges", st.force_pdf.edges, "m g");
  // The share of the analysed samples beyond each PDF's range, which its density leaves out.
  a.SetAttr("velocity_outside_fraction", st.velocity_pdf.outside_fraction);
  a.SetAttr("force_outside_fraction", st.force_pdf.outside_fraction);
  WriteEvents(a, st);
}

std::vector<Stick> ReadSticks(const h5::Group& analysis) {
  const std::vector<double> bounds = analysis.ReadDoubles("sticks");
  std::vector<Stick> sticks;
  for (std::size_t i = 0; i + 1 < bounds.size(); i += 2) sticks.push_back({0, 0, bounds[i], bounds[i + 1]});
  return sticks;
}

RunStatistics ReadAnalysis(const h5::Group& run) {
  const h5::Group a = run.OpenGroup("analysis");
  RunStatistics st;
  st.n_sticks = static_cast<int>(a.GetAttrInt("n_sticks"));
  for (const auto& [name, member] : kStoredStatistics) st.*member = a.GetAttrDouble(name);
  st.force_se_converged = a.GetAttrInt("force_se_converged") != 0;
  st.few_sticks = a.GetAttrInt("few_sticks") != 0;
  st.analysed_samples = static_cast<std::size_t>(a.GetAttrInt("analysed_samples"));
  st.sticks = ReadSticks(a);
  st.velocity_pdf = {a.ReadDoubles("velocity_pdf_edges"), a.ReadDoubles("velocity_pdf"),
                     a.GetAttrDouble("velocity_outside_fraction")};
  st.force_pdf = {a.ReadDoubles("force_pdf_edges"), a.ReadDoubles("force_pdf"),
                  a.GetAttrDouble("force_outside_fraction")};
  ReadEvents(run, a, st);
  return st;
}

namespace {

const char* const kContentDigest = "content_digest";

}  // namespace

void WriteContentDigest(h5::Group& group) { group.SetAttr(kContentDigest, group.ContentDigest(kContentDigest)); }

bool ContentDigestMatches(const h5::Group& group) {
  return !group.HasAttr(kContentDigest) || group.GetAttrString(kContentDigest) == group.ContentDigest(kContentDigest);
}

RunStatistics WriteRunFile(const std::string& path, const JobDef& job, const RunOutput& output, const RunMeta& meta,
                           const AnalysisDef& def) {
  const std::string temporary = TemporaryPathFor(path);
  RunStatistics stats;
  WriteOrRemove(path, temporary, [&] {
    h5::File file = h5::File::Create(temporary);
    h5::Group root = file.Root();
    WriteFileHeader(root);
    h5::Group run = WriteRun(root, job, output, meta);
    stats = AnalyzeStoredRun(run, def);
    file.Close();
    CommitFile(temporary, path);
  });
  return stats;
}

}  // namespace ss
