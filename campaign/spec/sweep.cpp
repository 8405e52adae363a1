#include "campaign/spec/sweep.h"

#include <algorithm>
#include <map>

#include "analysis/camera_frames.h"
#include "analysis/run_statistics.h"
#include "campaign/spec/analysis_json.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/json_text.h"
#include "campaign/spec/json_values.h"

namespace ss {

namespace {

using json = nlohmann::json;
using Problems = std::vector<std::string>;

// A sweep may not expand beyond this: a typo such as "seeds": 1000000000 must fail in a
// second, not fill the memory.
constexpr std::size_t kMaxJobs = 1000000;

std::string JoinLines(const Problems& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

// A value as shown in a message: its JSON text, cut short when long.
std::string Shown(const json& value) {
  std::string text = value.dump();
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

bool Contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// A JSON integer >= 0, whether parsed from text (unsigned) or built in code (signed).
bool IsNonNegativeInteger(const json& value) {
  return value.is_number_unsigned() || (value.is_number_integer() && value.get<std::int64_t>() >= 0);
}

// --- The top level --------------------------------------------------------------------------

void CheckTopLevelKeys(const json& sweep, Problems& problems) {
  for (auto it = sweep.begin(); it != sweep.end(); ++it) {
    if (Contains(SweepKeys(), it.key())) continue;
    if (Contains(JobKeys(), it.key()))  // most likely a job file given where a sweep belongs
      problems.push_back(it.key() + ": unknown key; job keys go in \"defaults\" or a grid");
    else
      problems.push_back(it.key() +
                         ": unknown key (a sweep holds name, description, defaults, "
                         "seeds, grids, analysis)");
  }
}

std::string ReadName(const json& sweep, Problems& problems) {
  auto it = sweep.find("name");
  if (it == sweep.end()) {
    problems.push_back("name: missing");
    return "";
  }
  if (!it->is_string() || it->get<std::string>().empty()) {
    problems.push_back("name: expected a non-empty string, got " + Shown(*it));
    return "";
  }
  return it->get<std::string>();
}

void CheckDescription(const json& sweep, Problems& problems) {
  auto it = sweep.find("description");
  if (it != sweep.end() && !it->is_string()) problems.push_back("description: expected a string, got " + Shown(*it));
}

// `where` is "seeds" at the top level, "grids[i].seeds" for a grid's own.
std::vector<std::uint64_t> SeedsFromCount(const json& count, const std::string& where, Problems& problems) {
  if (!IsNonNegativeInteger(count) || count.get<std::uint64_t>() == 0) {
    problems.push_back(where + ": a count must be a positive integer, got " + Shown(count));
    return {};
  }
  const std::uint64_t n = count.get<std::uint64_t>();
  if (n > kMaxJobs) {
    problems.push_back(where + ": " + std::to_string(n) + " seeds, more than a sweep may hold (" +
                       std::to_string(kMaxJobs) + " jobs)");
    return {};
  }
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 1; s <= n; ++s) seeds.push_back(s);
  return seeds;
}

std::vector<std::uint64_t> SeedsFromList(const json& list, const std::string& where_list, Problems& problems) {
  if (list.empty()) {
    problems.push_back(where_list + ": empty list");
    return {};
  }
  std::vector<std::uint64_t> seeds;
  bool ok = true;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = where_list + "[" + std::to_string(i) + "]";
    if (!IsNonNegativeInteger(list[i])) {
      problems.push_back(where + ": expected a non-negative integer, got " + Shown(list[i]));
      ok = false;
      continue;
    }
    const std::uint64_t seed = list[i].get<std::uint64_t>();
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) {
      problems.push_back(where + ": seed " + std::to_string(seed) + " is listed twice");
      ok = false;
    }
    seeds.push_back(seed);
  }
  return ok ? seeds : std::vector<std::uint64_t>{};
}

// "seeds": N means seeds 1..N; a list gives the seeds themselves.
std::vector<std::uint64_t> SeedsFrom(const json& value, const std::string& where, Problems& problems) {
  if (value.is_number()) return SeedsFromCount(value, where, problems);
  if (value.is_array()) return SeedsFromList(value, where, problems);
  problems.push_back(where + ": expected a positive integer or a list of non-negative integers, got " + Shown(value));
  return {};
}

std::vector<std::uint64_t> ReadSeeds(const json& sweep, Problems& problems) {
  auto it = sweep.find("seeds");
  if (it == sweep.end()) {
    problems.push_back("seeds: missing (a count N for seeds 1..N, or a list of seeds)");
    return {};
  }
  return SeedsFrom(*it, "seeds", problems);
}

// A key of `defaults` or of a grid must be a job key; seeds come only from "seeds".
bool CheckJobKey(const std::string& where, const std::string& key, Problems& problems) {
  if (key == "seed") {
    problems.push_back(where + ".seed: seeds are set by \"seeds\" (the sweep's, or a grid's own), not here");
    return false;
  }
  if (!Contains(JobKeys(), key)) {
    problems.push_back(where + "." + key + ": not a job key");
    return false;
  }
  return true;
}

json ReadDefaults(const json& sweep, Problems& problems) {
  json defaults = json::object();
  auto it = sweep.find("defaults");
  if (it == sweep.end()) return defaults;
  if (!it->is_object()) {
    problems.push_back("defaults: expected an object of job keys, got " + Shown(*it));
    return defaults;
  }
  for (auto entry = it->begin(); entry != it->end(); ++entry)
    if (CheckJobKey("defaults", entry.key(), problems)) defaults[entry.key()] = entry.value();
  return defaults;
}

// --- The analysis block ---------------------------------------------------------------------

// ValidateAnalysisDef says "AnalysisDef::force_max must be ..."; the user wrote analysis.force_max.
std::string LocatedAnalysisProblem(const std::string& what) {
  const std::string prefix = "AnalysisDef::";
  if (what.rfind(prefix, 0) != 0) return "analysis: " + what;
  const std::string rest = what.substr(prefix.size());
  const std::size_t space = rest.find(' ');
  return "analysis." + rest.substr(0, space) + ":" + rest.substr(space);
}

AnalysisDef ReadAnalysis(const json& sweep, Problems& problems) {
  AnalysisDef def;
  auto it = sweep.find("analysis");
  if (it == sweep.end()) return def;
  if (!it->is_object()) {
    problems.push_back("analysis: expected an object of analysis settings, got " + Shown(*it));
    return def;
  }
  const std::size_t before = problems.size();
  def = AnalysisFromJson(*it, problems);
  if (problems.size() != before) return def;  // ranges mean little once a type is wrong
  try {
    ValidateAnalysisDef(def);
  } catch (const std::invalid_argument& e) {
    problems.push_back(LocatedAnalysisProblem(e.what()));
  }
  return def;
}

// Camera frames must span a recorded interval of every job: checked here, since a job's run would
// otherwise be refused only at its analysis, after all its steps.
void CheckFramesFitJobs(const AnalysisDef& def, const std::vector<JobDef>& jobs, Problems& problems) {
  if (!(def.velocity_frame_interval > 0.0)) return;
  for (const JobDef& job : jobs) {
    const double recorded = job.method.record_interval * job.method.dt;
    if (FramesSpanRecordedInterval(def.velocity_frame_interval, recorded)) continue;
    problems.push_back("analysis.velocity_frame_interval: " + Shown(json(def.velocity_frame_interval)) +
                       " is shorter than job " + JobId(job) + "'s recorded interval, record_interval x dt = " +
                       Shown(json(recorded)) + "; a frame must span at least one recorded interval");
    return;  // one job says it
  }
}

// --- Grids ----------------------------------------------------------------------------------

// One key of a grid and the values it takes (a scalar is a list of one).
struct Axis {
  std::string key;
  std::vector<json> values;
};

struct Grid {
  std::size_t index = 0;
  std::vector<Axis> axes;            // sorted by key, so the key order in the file does not matter
  std::vector<std::uint64_t> seeds;  // the grid's own "seeds"; empty: the sweep's
};

std::string GridName(std::size_t index) { return "grids[" + std::to_string(index) + "]"; }

// A grid with a bad key is left out whole: its jobs would only repeat the same problem.
bool ReadGrid(const json& object, std::size_t index, Grid& grid, Problems& problems) {
  const std::string where = GridName(index);
  if (!object.is_object()) {
    problems.push_back(where + ": expected an object of job keys, got " + Shown(object));
    return false;
  }
  grid.index = index;
  bool ok = true;
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (it.key() == "seeds") {  // e.g. more seeds for the reference than for the rest
      grid.seeds = SeedsFrom(*it, where + ".seeds", problems);
      ok = ok && !grid.seeds.empty();
      continue;
    }
    if (!CheckJobKey(where, it.key(), problems)) {
      ok = false;
      continue;
    }
    Axis axis{it.key(), {}};
    if (!it->is_array())
      axis.values.push_back(*it);
    else
      for (const json& value : *it) axis.values.push_back(value);
    if (axis.values.empty()) {
      problems.push_back(where + "." + it.key() + ": empty list");
      ok = false;
    }
    grid.axes.push_back(std::move(axis));
  }
  std::sort(grid.axes.begin(), grid.axes.end(), [](const Axis& a, const Axis& b) { return a.key < b.key; });
  return ok;
}

std::vector<Grid> ReadGrids(const json& sweep, Problems& problems) {
  auto it = sweep.find("grids");
  if (it == sweep.end()) {
    problems.push_back("grids: missing");
    return {};
  }
  if (!it->is_array()) {
    problems.push_back("grids: expected a list of objects, got " + Shown(*it));
    return {};
  }
  if (it->empty()) {
    problems.push_back("grids: empty list; the sweep has no jobs");
    return {};
  }
  std::vector<Grid> grids;
  for (std::size_t i = 0; i < it->size(); ++i) {
    Grid grid;
    if (ReadGrid((*it)[i], i, grid, problems)) grids.push_back(std::move(grid));
  }
  return grids;
}

std::size_t CombinationCount(const Grid& grid) {
  std::size_t count = 1;
  for (const Axis& axis : grid.axes) count = std::min(count * axis.values.size(), kMaxJobs + 1);
  return count;
}

// The i-th combination of a grid, the first key slowest (an odometer).
json Combination(const Grid& grid, std::size_t i) {
  json combination = json::object();
  for (std::size_t a = grid.axes.size(); a-- > 0;) {
    const Axis& axis = grid.axes[a];
    combination[axis.key] = axis.values[i % axis.values.size()];
    i /= axis.values.size();
  }
  return combination;
}

// "grids[1] {mu_d_pb: 0.5, phi: 0.9}"
std::string CombinationLabel(std::size_t grid_index, const json& combination) {
  std::string label = GridName(grid_index) + " {";
  for (auto it = combination.begin(); it != combination.end(); ++it)
    label += (it == combination.begin() ? "" : ", ") + it.key() + ": " + Shown(it.value());
  return label + "}";
}

// --- Job problems, each reported once -------------------------------------------------------

// The problems of one grid's jobs. A problem usually has nothing to do with the seed, and often
// nothing to do with the combination (a bad default): each distinct text is reported once, at
// the combination where it first appeared, saying how far it reaches.
class JobProblemLog {
 public:
  void Add(const std::string& label, std::uint64_t seed, const std::string& text) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.text == text; });
    if (it == entries_.end()) {
      entries_.push_back({text, label, {seed}, 1, label});
    } else if (it->last_label != label) {
      ++it->combinations;
      it->last_label = label;
    } else if (label == it->first_label) {
      it->seeds.push_back(seed);
    }
  }

  // With the seeds themselves in error, the jobs were checked under a stand-in seed: name none.
  void AppendTo(Problems& problems, std::size_t seed_count, bool seeds_valid) const {
    for (const Entry& e : entries_) {
      std::string where = e.first_label + (seeds_valid ? SeedPhrase(e.seeds, seed_count) : "");
      if (e.combinations > 1)
        where += " and " + std::to_string(e.combinations - 1) + " more combination" + (e.combinations > 2 ? "s" : "");
      problems.push_back(where + ": " + e.text);
    }
  }

 private:
  struct Entry {
    std::string text;
    std::string first_label;
    std::vector<std::uint64_t> seeds;  // the seeds of first_label that have it
    std::size_t combinations;          // combinations that have it, first_label included
    std::string last_label;
  };

  static std::string SeedPhrase(const std::vector<std::uint64_t>& seeds, std::size_t seed_count) {
    if (seeds.size() == seed_count && seed_count > 1) return ", all seeds";
    std::string phrase = seeds.size() == 1 ? " seed " : " seeds ";
    for (std::size_t i = 0; i < seeds.size(); ++i) phrase += (i ? ", " : "") + std::to_string(seeds[i]);
    return phrase;
  }

  std::vector<Entry> entries_;
};

// Expands every grid into jobs: defaults, then the combination, then the seed, each parsed
// like a job file. Two jobs with the same JobId are reported as duplicates.
std::vector<JobDef> ExpandJobs(const json& defaults, const std::vector<Grid>& grids,
                               const std::vector<std::uint64_t>& seeds, bool seeds_valid, Problems& problems) {
  const auto seeds_of = [&](const Grid& grid) -> const std::vector<std::uint64_t>& {
    return grid.seeds.empty() ? seeds : grid.seeds;
  };
  std::size_t total = 0;
  for (const Grid& grid : grids) total = std::min(total + CombinationCount(grid) * seeds_of(grid).size(), kMaxJobs + 1);
  if (total > kMaxJobs) {
    problems.push_back("grids: more than " + std::to_string(kMaxJobs) + " jobs");
    return {};
  }
  std::vector<JobDef> jobs;
  std::map<std::string, std::string> label_of_id;  // JobId -> combination that first gave it
  for (const Grid& grid : grids) {
    JobProblemLog log;
    for (std::size_t c = 0; c < CombinationCount(grid); ++c) {
      const json combination = Combination(grid, c);
      const std::string label = CombinationLabel(grid.index, combination);
      for (const std::uint64_t seed : seeds_of(grid)) {
        json object = defaults;
        object.update(combination);
        object["seed"] = seed;
        try {
          jobs.push_back(JobFromJson(object));
        } catch (const JobError& e) {
          for (const std::string& p : e.problems()) log.Add(label, seed, p);
          continue;
        }
        const auto [it, fresh] = label_of_id.emplace(JobId(jobs.back()), label);
        if (!fresh)
          log.Add(label, seed,
                  "duplicate job: the same job (same JobId) as " + it->second +
                      (it->second == label ? " (a value listed twice)" : ""));
      }
    }
    log.AppendTo(problems, seeds_of(grid).size(), seeds_valid || !grid.seeds.empty());
  }
  return jobs;
}

}  // namespace

SweepError::SweepError(const std::vector<std::string>& problems)
    : std::runtime_error(JoinLines(problems)), problems_(problems) {}

const std::vector<std::string>& SweepKeys() {
  static const std::vector<std::string> keys = {"name", "description", "defaults", "seeds", "grids", "analysis"};
  return keys;
}

SweepDef ParseSweep(const json& sweep) {
  if (!sweep.is_object()) throw SweepError({"sweep: expected a JSON object, got " + Shown(sweep)});
  Problems problems;
  SweepDef def;
  CheckTopLevelKeys(sweep, problems);
  def.name = ReadName(sweep, problems);
  CheckDescription(sweep, problems);
  const json defaults = ReadDefaults(sweep, problems);
  std::vector<std::uint64_t> seeds = ReadSeeds(sweep, problems);
  // With the seeds in error the jobs are still checked, under seed 1: their problems are their own.
  const bool seeds_valid = !seeds.empty();
  if (!seeds_valid) seeds = {1};
  const std::vector<Grid> grids = ReadGrids(sweep, problems);
  def.analysis = ReadAnalysis(sweep, problems);
  def.jobs = ExpandJobs(defaults, grids, seeds, seeds_valid, problems);
  CheckFramesFitJobs(def.analysis, def.jobs, problems);
  if (problems.empty() && def.jobs.empty()) problems.push_back("grids: the sweep has no jobs");
  if (!problems.empty()) throw SweepError(problems);
  def.canonical_text = sweep.dump();  // nlohmann::json keeps object keys sorted
  def.hash = Fnv1a64Hex(def.canonical_text);
  return def;
}

SweepDef ParseSweepText(const std::string& text) { return ParseSweep(ParseJsonText(text)); }

SweepDef ReadSweepFile(const std::string& path) {
  json sweep;
  try {
    sweep = ParseJsonText(ReadTextFile(path));
  } catch (const JsonTextError& e) {
    throw SweepError({path + ": " + e.what()});
  }
  return ParseSweep(sweep);
}

SweepDef SweepWithAnalysis(const std::string& sweep_text, const AnalysisDef& def) {
  json sweep = json::parse(sweep_text);
  sweep["analysis"] = AnalysisToJson(def);
  // Left out at its default, as in the sweeps written before it: re-analysed under the
  // defaults, an archive keeps its sweep text and hash, and older builds can still read it.
  if (def.velocity_frame_interval == 0.0) sweep["analysis"].erase("velocity_frame_interval");
  return ParseSweep(sweep);
}

std::string SweepDifferences(const std::string& before_text, const std::string& after_text) {
  const json before = json::parse(before_text), after = json::parse(after_text);
  std::string lines;
  for (const json& op : json::diff(before, after)) {
    const std::string path = op.at("path");
    const json::json_pointer pointer(path);
    lines += "  " + op.at("op").get<std::string>() + " " + path;
    if (before.contains(pointer)) lines += ": " + before.at(pointer).dump();
    if (op.contains("value")) lines += " -> " + op.at("value").dump();
    lines += "\n";
  }
  return lines;
}

// Box2D's step costs about (bodies + velocity iterations x touching contacts), and the contacts
// grow with the grains, so a job costs steps x grains x (1 + velocity_iterations / 10).
// Position iterations stop early once overlaps are within the slop and barely count: 2000 steps
// of the reference scene at 10 velocity iterations ran as fast with 100 position iterations as
// with 10. Measured ratio of 100 to 10 velocity iterations: 5.2 (the model says 5.5).
double EstimatedCost(const JobDef& job) {
  const double grains = job.counts.total();
  return static_cast<double>(job.steps) * grains * (1.0 + job.method.velocity_iterations / 10.0);
}

// Calibrated with `stickslip run` on this project's 2-core build machine, shared with other
// builds and tests (load 2 to 6), so the numbers are on the slow side:
//   reference scene, phi 0.7724 (1097 grains), 100 velocity iterations:
//     2000 steps    445 steps/s   2.2 ms/step   1.9e-7 s per cost unit
//     100000 steps  356 steps/s   2.8 ms/step   2.3e-7 s per cost unit
//   the same at 10 velocity (and 10 position) iterations:
//     20000 steps   1777 steps/s  0.56 ms/step  2.6e-7 s per cost unit
//     200000 steps  1496 steps/s  0.67 ms/step  3.0e-7 s per cost unit
//   the demo's cell (386-426 grains, 10 iterations), two jobs at a time: 2.2-2.9e-7.
// Touching contacts keep growing through the first 200 time units (500 -> 1200 in the reference
// scene), so later steps cost more than these early ones: 3.0e-7 is taken, the slow end.
// Lower packing fractions run faster (phi 0.6480 took 0.4 of the time per step of phi 0.7724 at
// 100 iterations: fewer contacts per grain), so the estimate errs long there.
// Each job also packs its grains and writes its file: about a second.
constexpr double kSecondsPerCostUnit = 3.0e-7;
constexpr double kSecondsPerJobSetup = 1.0;

double EstimatedSeconds(const JobDef& job) { return kSecondsPerJobSetup + kSecondsPerCostUnit * EstimatedCost(job); }

double MeasuredOverEstimated(const std::vector<JobDef>& jobs, const std::map<std::string, double>& measured_seconds) {
  double measured = 0.0, estimated = 0.0;
  for (const JobDef& job : jobs) {
    const auto it = measured_seconds.find(JobId(job));
    if (it == measured_seconds.end() || !(it->second > 0.0)) continue;
    measured += it->second;
    estimated += EstimatedSeconds(job);
  }
  return estimated > 0.0 ? measured / estimated : 0.0;
}

}  // namespace ss
