#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "campaign/spec/analysis_json.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/json_values.h"
#include "campaign/spec/parameter_point.h"
#include "campaign/spec/sweep.h"

namespace ss {
namespace {

using json = nlohmann::json;

// The smallest valid sweep: one grid of one point, two seeds.
json ValidSweep() {
  return json::parse(R"({
    "name": "test",
    "defaults": {"mu_d_pb": 0.36, "mu_s_pb": 1.0, "steps": 1000},
    "seeds": 2,
    "grids": [{"phi": 0.7724}]
  })");
}

// Every problem ParseSweep reports, one per line; empty when the sweep parses.
std::string ProblemsOf(const json& sweep) {
  try {
    ParseSweep(sweep);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t CountOf(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

// --- Expansion ------------------------------------------------------------------------------

TEST(SweepExpansion, ProductOfListsFirstSortedKeySlowestSeedFastest) {
  json sweep = ValidSweep();
  sweep["grids"] = json::parse(R"([{"phi": [0.7724, 0.7619], "mu_d_pb": [0.1, 0.2, 0.3]}])");
  const SweepDef def = ParseSweep(sweep);
  ASSERT_EQ(def.jobs.size(), 3u * 2u * 2u);
  // Sorted keys: mu_d_pb before phi, so mu_d_pb is the slowest; then phi; the seed fastest.
  std::size_t i = 0;
  for (double mu_d : {0.1, 0.2, 0.3})
    for (double phi : {0.7724, 0.7619})
      for (std::uint64_t seed : {1u, 2u}) {
        SCOPED_TRACE(i);
        EXPECT_EQ(def.jobs[i].mu_d_pb, mu_d);
        EXPECT_EQ(def.jobs[i].phi, phi);
        EXPECT_EQ(def.jobs[i].seed, seed);
        ++i;
      }
}

TEST(SweepExpansion, KeyOrderInTheFileDoesNotChangeTheJobOrder) {
  const char* a = R"({"name": "t", "seeds": 1, "defaults": {"steps": 10},
      "grids": [{"phi": [0.7724, 0.7619], "mu_d_pb": [0.1, 0.2], "mu_s_pb": 1.0}]})";
  const char* b = R"({"grids": [{"mu_s_pb": 1.0, "mu_d_pb": [0.1, 0.2], "phi": [0.7724, 0.7619]}],
      "defaults": {"steps": 10}, "seeds": 1, "name": "t"})";
  const SweepDef da = ParseSweep(json::parse(a)), db = ParseSweep(json::parse(b));
  ASSERT_EQ(da.jobs.size(), 4u);
  ASSERT_EQ(db.jobs.size(), 4u);
  for (std::size_t i = 0; i < da.jobs.size(); ++i) EXPECT_EQ(JobId(da.jobs[i]), JobId(db.jobs[i]));
}

TEST(SweepExpansion, ScalarsAreFixedAndGridsAreJoinedInOrder) {
  json sweep = ValidSweep();
  sweep["seeds"] = 1;
  sweep["grids"] = json::parse(R"([{"phi": 0.7724, "mu_d_pb": [0.0, 0.1]},
                                   {"phi": [0.6480, 0.6589, 0.6691], "mu_d_pb": 0.2}])");
  const SweepDef def = ParseSweep(sweep);
  ASSERT_EQ(def.jobs.size(), 2u + 3u);
  const std::vector<std::pair<double, double>> expected = {
      {0.7724, 0.0}, {0.7724, 0.1}, {0.6480, 0.2}, {0.6589, 0.2}, {0.6691, 0.2}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(def.jobs[i].phi, expected[i].first) << i;
    EXPECT_EQ(def.jobs[i].mu_d_pb, expected[i].second) << i;
  }
}

TEST(SweepExpansion, SeedsAsACountAreOneToN) {
  json sweep = ValidSweep();
  sweep["seeds"] = 4;
  const SweepDef def = ParseSweep(sweep);
  ASSERT_EQ(def.jobs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(def.jobs[i].seed, i + 1);
}

TEST(SweepExpansion, SeedsAsAListKeepTheirOrder) {
  json sweep = ValidSweep();
  sweep["seeds"] = {7, 0, 3};
  const SweepDef def = ParseSweep(sweep);
  ASSERT_EQ(def.jobs.size(), 3u);
  EXPECT_EQ(def.jobs[0].seed, 7u);
  EXPECT_EQ(def.jobs[1].seed, 0u);
  EXPECT_EQ(def.jobs[2].seed, 3u);
}

TEST(SweepExpansion, AGridsOwnSeedsReplaceTheSweeps) {
  json sweep = ValidSweep();  // seeds 1, 2
  sweep["grids"] = json::parse(R"([{"phi": 0.7724, "seeds": 4}, {"phi": 0.7619}, {"phi": 0.7414, "seeds": [9]}])");
  std::vector<std::uint64_t> seeds;
  for (const JobDef& job : ParseSweep(sweep).jobs) seeds.push_back(job.seed);
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 1, 2, 9}));
  for (const json& bad : {json(0), json::array(), json("many"), json::parse("[1, 1]")}) {
    sweep["grids"][0]["seeds"] = bad;
    EXPECT_TRUE(Has(ProblemsOf(sweep), "grids[0].seeds")) << bad;
  }
}

TEST(SweepExpansion, GridValuesOverrideDefaults) {
  json sweep = ValidSweep();
  sweep["defaults"]["velocity_iterations"] = 10;
  sweep["defaults"]["phi"] = 0.6480;
  sweep["grids"] = json::parse(R"([{"mu_d_pb": 0.1}, {"phi": 0.7724}])");
  sweep["seeds"] = 1;
  const SweepDef def = ParseSweep(sweep);
  ASSERT_EQ(def.jobs.size(), 2u);
  EXPECT_EQ(def.jobs[0].mu_d_pb, 0.1);   // from the grid
  EXPECT_EQ(def.jobs[0].phi, 0.6480);    // from the defaults
  EXPECT_EQ(def.jobs[1].mu_d_pb, 0.36);  // from the defaults
  EXPECT_EQ(def.jobs[1].phi, 0.7724);    // from the grid
  for (const JobDef& job : def.jobs) {
    EXPECT_EQ(job.method.velocity_iterations, 10);
    EXPECT_EQ(job.steps, 1000);
  }
}

TEST(SweepExpansion, JobsAreParsedLikeJobFiles) {
  json sweep = ValidSweep();
  sweep["defaults"].erase("steps");
  sweep["defaults"]["revolutions"] = 2;
  const SweepDef def = ParseSweep(sweep);
  json job = json::parse(R"({"phi": 0.7724, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "revolutions": 2, "seed": 2})");
  EXPECT_EQ(JobId(def.jobs[1]), JobId(JobFromJson(job)));
  EXPECT_EQ(def.jobs[1].counts.large, 292);  // resolved from phi, as for a job file
}

TEST(SweepExpansion, AnalysisBlockIsRead) {
  json sweep = ValidSweep();
  EXPECT_EQ(ParseSweep(sweep).analysis.skip_revolutions, AnalysisDef{}.skip_revolutions);
  sweep["analysis"] = {
      {"skip_revolutions", 0.02}, {"force_max", 400.0}, {"force_bins", 80}, {"min_sticks_for_statistics", 3}};
  const AnalysisDef a = ParseSweep(sweep).analysis;
  EXPECT_EQ(a.skip_revolutions, 0.02);
  EXPECT_EQ(a.force_max, 400.0);
  EXPECT_EQ(a.force_bins, 80);
  EXPECT_EQ(a.min_sticks_for_statistics, 3);
  EXPECT_EQ(a.omega_threshold, AnalysisDef{}.omega_threshold);  // untouched fields keep defaults
  EXPECT_EQ(a.velocity_frame_interval, 0.0);                    // the recorded omega
}

// The camera velocity's setting goes through the sweep's block and back through its JSON (what
// the master sends a worker, and what a re-analysed archive's sweep text holds).
TEST(SweepExpansion, VelocityFrameIntervalRoundTrips) {
  json sweep = ValidSweep();
  sweep["analysis"] = {{"velocity_frame_interval", 0.55368}};
  const AnalysisDef a = ParseSweep(sweep).analysis;
  EXPECT_EQ(a.velocity_frame_interval, 0.55368);
  EXPECT_EQ(a.velocity_frame_interval, kCameraFrameInterval);
  const json text = AnalysisToJson(a);
  EXPECT_EQ(text.at("velocity_frame_interval"), 0.55368);
  std::vector<std::string> problems;
  EXPECT_EQ(AnalysisFromJson(json::parse(text.dump()), problems).velocity_frame_interval, 0.55368);
  EXPECT_TRUE(problems.empty());
  EXPECT_NE(ParseSweep(sweep).hash, ParseSweep(ValidSweep()).hash);
}

TEST(SweepExpansion, CanonicalTextAndHashIgnoreKeyOrderAndWhitespace) {
  const SweepDef a = ParseSweep(json::parse(R"({"name": "t", "seeds": 2,
      "defaults": {"mu_s_pb": 1.0, "mu_d_pb": 0.36, "steps": 1000}, "grids": [{"phi": 0.7724}]})"));
  const SweepDef b = ParseSweep(json::parse(R"({"grids":[{"phi":0.7724}],
      "defaults":{"steps":1000,"mu_d_pb":0.36,"mu_s_pb":1.0},"seeds":2,"name":"t"})"));
  EXPECT_EQ(a.canonical_text, b.canonical_text);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(
      a.canonical_text,
      R"({"defaults":{"mu_d_pb":0.36,"mu_s_pb":1.0,"steps":1000},"grids":[{"phi":0.7724}],"name":"t","seeds":2})");
  EXPECT_EQ(a.hash, Fnv1a64Hex(a.canonical_text));
  EXPECT_EQ(a.hash.size(), 16u);
  EXPECT_EQ(a.name, "t");
}

TEST(SweepExpansion, HashChangesWithAnyValue) {
  const SweepDef base = ParseSweep(ValidSweep());
  json changed = ValidSweep();
  changed["defaults"]["steps"] = 1001;
  EXPECT_NE(ParseSweep(changed).hash, base.hash);
  changed = ValidSweep();
  changed["seeds"] = 3;
  EXPECT_NE(ParseSweep(changed).hash, base.hash);
  changed = ValidSweep();
  changed["analysis"] = {{"skip_revolutions", 0.5}};  // analysis settings are part of the campaign
  EXPECT_NE(ParseSweep(changed).hash, base.hash);
}

// --- Errors: each names its place ------------------------------------------------------------

TEST(SweepErrors, NotAnObject) { EXPECT_TRUE(Has(ProblemsOf(json::array()), "sweep: expected a JSON object")); }

TEST(SweepErrors, UnknownTopLevelKey) {
  json sweep = ValidSweep();
  sweep["grid"] = json::array();
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grid: unknown key (a sweep holds"));
  // A job file given as a sweep: its keys are told where they belong.
  sweep["phi"] = 0.7724;
  EXPECT_TRUE(Has(ProblemsOf(sweep), "phi: unknown key; job keys go in \"defaults\" or a grid"));
}

TEST(SweepErrors, NameMissingOrNotAString) {
  json sweep = ValidSweep();
  sweep.erase("name");
  EXPECT_TRUE(Has(ProblemsOf(sweep), "name: missing"));
  sweep["name"] = 3;
  EXPECT_TRUE(Has(ProblemsOf(sweep), "name: expected a non-empty string"));
}

TEST(SweepErrors, SeedsOfTheWrongKind) {
  json sweep = ValidSweep();
  for (const json& bad : {json(0), json(-2), json(1.5), json("3")}) {
    sweep["seeds"] = bad;
    EXPECT_TRUE(Has(ProblemsOf(sweep), "seeds:")) << bad;
  }
  sweep["seeds"] = json::array();
  EXPECT_TRUE(Has(ProblemsOf(sweep), "seeds: empty list"));
  sweep["seeds"] = {1, -1};
  EXPECT_TRUE(Has(ProblemsOf(sweep), "seeds[1]: expected a non-negative integer"));
  sweep["seeds"] = {1, 2, 1};
  EXPECT_TRUE(Has(ProblemsOf(sweep), "seeds[2]: seed 1 is listed twice"));
  sweep.erase("seeds");
  EXPECT_TRUE(Has(ProblemsOf(sweep), "seeds: missing"));
}

TEST(SweepErrors, GridsNotAListOrAGridNotAnObject) {
  json sweep = ValidSweep();
  sweep["grids"] = {{"phi", 0.7724}};
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids: expected a list of objects"));
  sweep["grids"] = json::parse(R"([{"phi": 0.7724}, [0.7619]])");
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids[1]: expected an object"));
  sweep.erase("grids");
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids: missing"));
}

TEST(SweepErrors, GridKeyThatIsNoJobKeyOrIsTheSeed) {
  json sweep = ValidSweep();
  sweep["grids"] = json::parse(R"([{"phi": 0.7724}, {"phii": [0.7724], "seed": [1, 2]}])");
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "grids[1].phii: not a job key"));
  EXPECT_TRUE(Has(problems, "grids[1].seed: seeds are set by \"seeds\""));
}

TEST(SweepErrors, DefaultsKeyThatIsNoJobKeyOrIsTheSeed) {
  json sweep = ValidSweep();
  sweep["defaults"]["seed"] = 4;
  sweep["defaults"]["mu_pb"] = 0.3;
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "defaults.seed: seeds are set by \"seeds\""));
  EXPECT_TRUE(Has(problems, "defaults.mu_pb: not a job key"));
  EXPECT_EQ(CountOf(problems, "mu_pb"), 1u);  // not repeated by every job
  sweep["defaults"] = json::array();
  EXPECT_TRUE(Has(ProblemsOf(sweep), "defaults: expected an object"));
}

TEST(SweepErrors, EmptyListInAGrid) {
  json sweep = ValidSweep();
  sweep["grids"] = json::parse(R"([{"phi": 0.7724, "mu_d_pb": []}])");
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids[0].mu_d_pb: empty list"));
}

TEST(SweepErrors, EmptySweep) {
  json sweep = ValidSweep();
  sweep["grids"] = json::array();
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids: empty list; the sweep has no jobs"));
}

TEST(SweepErrors, TooManyJobsFailsFast) {
  json sweep = ValidSweep();
  sweep["seeds"] = 100000;
  std::vector<double> mu(20, 0.1);
  sweep["grids"] = {{{"phi", 0.7724}, {"mu_d_pb", mu}}};
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids: more than 1000000 jobs"));
}

TEST(SweepErrors, InvalidJobNamesItsGridCombinationOnce) {
  json sweep = ValidSweep();
  sweep["seeds"] = 3;
  sweep["grids"] = json::parse(R"([{"phi": 0.7724}, {"phi": [0.7619, 0.9], "mu_d_pb": 0.1}])");
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "grids[1] {mu_d_pb: 0.1, phi: 0.9}, all seeds: phi: packing fraction")) << problems;
  EXPECT_EQ(CountOf(problems, "packing fraction"), 1u) << problems;  // once, not once per seed
  EXPECT_FALSE(Has(problems, "0.7619")) << problems;
  sweep["seeds"] = {5};
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids[1] {mu_d_pb: 0.1, phi: 0.9} seed 5: phi: packing fraction"));
}

TEST(SweepErrors, DynamicAboveStaticFriction) {
  json sweep = ValidSweep();
  sweep["grids"] = json::parse(R"([{"phi": 0.7724, "mu_d_pb": [0.36, 0.5], "mu_s_pb": 0.4}])");
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems,
                  "grids[0] {mu_d_pb: 0.5, mu_s_pb: 0.4, phi: 0.7724}, all seeds: "
                  "mu_d_pb: mu_d_pb (0.5) must not exceed mu_s_pb (0.4)"))
      << problems;
  EXPECT_EQ(CountOf(problems, "must not exceed"), 1u) << problems;
}

TEST(SweepErrors, ABadDefaultIsReportedOncePerGrid) {
  json sweep = ValidSweep();
  sweep["defaults"]["dt"] = -0.001;
  sweep["grids"] = json::parse(R"([{"phi": [0.7724, 0.7619, 0.7513]}])");
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "grids[0] {phi: 0.7724}, all seeds and 2 more combinations: dt: must be > 0")) << problems;
  EXPECT_EQ(CountOf(problems, "dt:"), 1u) << problems;
}

TEST(SweepErrors, DuplicateJobsNameBothCombinations) {
  json sweep = ValidSweep();
  sweep["grids"] = json::parse(R"([{"phi": [0.7724, 0.7619]},
                                   {"phi": 0.7619, "mu_s_pb": 1.0, "steps": 1000},
                                   {"phi": 0.7513, "mu_d_pb": [0.2, 0.2]}])");
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems,
                  "grids[1] {mu_s_pb: 1.0, phi: 0.7619, steps: 1000}, all seeds: duplicate job: "
                  "the same job (same JobId) as grids[0] {phi: 0.7619}"))
      << problems;
  EXPECT_TRUE(Has(problems,
                  "grids[2] {mu_d_pb: 0.2, phi: 0.7513}, all seeds: duplicate job: "
                  "the same job (same JobId) as grids[2] {mu_d_pb: 0.2, phi: 0.7513} (a value listed twice)"))
      << problems;
  EXPECT_EQ(CountOf(problems, "duplicate job"), 2u) << problems;
}

TEST(SweepErrors, RevolutionsAndTheirStepsAreTheSameJob) {
  // Two revolutions are 2 * 1454441 steps at the default dt: the same job under two spellings.
  json sweep = ValidSweep();
  sweep["defaults"].erase("steps");
  sweep["grids"] = json::parse(R"([{"phi": 0.7724, "revolutions": 2}, {"phi": 0.7724, "steps": 2908882}])");
  EXPECT_TRUE(Has(ProblemsOf(sweep), "grids[1] {phi: 0.7724, steps: 2908882}, all seeds: duplicate job"));
}

TEST(SweepErrors, AnalysisBlock) {
  json sweep = ValidSweep();
  sweep["analysis"] = 3;
  EXPECT_TRUE(Has(ProblemsOf(sweep), "analysis: expected an object"));
  sweep["analysis"] = {{"skip", 0.1}, {"force_bins", 2.5}};
  std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "analysis.skip: unknown key"));
  EXPECT_TRUE(Has(problems, "analysis.force_bins: expected an integer"));
  sweep["analysis"] = {{"force_min", 10.0}, {"force_max", 5.0}};
  problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "analysis.force_max: must be finite and > force_min")) << problems;
  sweep["analysis"] = {{"velocity_frame_interval", -0.5}};
  problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "analysis.velocity_frame_interval: must be finite and >= 0")) << problems;
  sweep["analysis"] = {{"velocity_frame_interval", "camera"}};
  EXPECT_TRUE(Has(ProblemsOf(sweep), "analysis.velocity_frame_interval: expected a number"));
}

// Frames finer than a job's recorded samples are refused with the sweep, not after the job ran.
TEST(SweepErrors, VelocityFramesShorterThanAJobsRecordedInterval) {
  json sweep = ValidSweep();
  sweep["defaults"]["record_interval"] = 1000;  // a sample every 1.0 at dt 0.001
  sweep["analysis"] = {{"velocity_frame_interval", 0.55368}};
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "analysis.velocity_frame_interval: 0.55368 is shorter than job ")) << problems;
  EXPECT_TRUE(Has(problems, "record_interval x dt = 1.0")) << problems;
  sweep["analysis"] = {{"velocity_frame_interval", 1.0}};  // exactly one recorded interval
  EXPECT_EQ(ProblemsOf(sweep), "");
  sweep["defaults"]["record_interval"] = 100;
  sweep["analysis"] = {{"velocity_frame_interval", 0.1}};
  EXPECT_EQ(ProblemsOf(sweep), "");
}

TEST(SweepErrors, EveryProblemIsReportedInOneGo) {
  json sweep = ValidSweep();
  sweep["extra"] = 1;
  sweep["seeds"] = 0;
  sweep["grids"] = json::parse(R"([{"phi": [0.9]}, {"bogus": 1}])");
  const std::string problems = ProblemsOf(sweep);
  EXPECT_TRUE(Has(problems, "extra: unknown key"));
  EXPECT_TRUE(Has(problems, "seeds: a count must be a positive integer"));
  // The jobs are still checked, and no seed is named: the seeds are what is wrong.
  EXPECT_TRUE(Has(problems, "grids[0] {phi: 0.9}: phi: packing fraction")) << problems;
  EXPECT_TRUE(Has(problems, "grids[1].bogus: not a job key"));
}

TEST(SweepErrors, UnreadableFiles) {
  EXPECT_THROW(ReadSweepFile("/nonexistent/sweep.json"), SweepError);
  const std::string path = ::testing::TempDir() + "sweep_not_json.json";
  { std::ofstream(path) << "{\"name\": "; }
  try {
    ReadSweepFile(path);
    FAIL();
  } catch (const SweepError& e) {
    EXPECT_TRUE(Has(e.what(), "not valid JSON"));
  }
}

// --- Cost -----------------------------------------------------------------------------------

TEST(SweepCost, GrowsWithStepsGrainsAndVelocityIterations) {
  JobDef job = JobFromJson(json::parse(R"({"phi": 0.7724, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "seed": 1,
      "steps": 1000, "velocity_iterations": 100})"));
  EXPECT_DOUBLE_EQ(EstimatedCost(job), 1000.0 * 1097 * 11);
  JobDef fewer_iterations = job;
  fewer_iterations.method.velocity_iterations = 10;
  EXPECT_DOUBLE_EQ(EstimatedCost(job) / EstimatedCost(fewer_iterations), 5.5);
  JobDef longer = job;
  longer.steps *= 3;
  EXPECT_DOUBLE_EQ(EstimatedCost(longer), 3 * EstimatedCost(job));
  // The calibration: 100000 reference steps at 100 iterations took 280 s (2.8 ms/step); the
  // estimate may err long (contacts grow later in a run), not short.
  job.steps = 100000;
  EXPECT_GT(EstimatedSeconds(job), 280.0);
  EXPECT_LT(EstimatedSeconds(job), 1.5 * 280.0);
}

TEST(SweepCost, MeasuredOverEstimatedWeighsTheMeasuredJobsOnly) {
  JobDef a = JobFromJson(json::parse(R"({"phi": 0.7724, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "seed": 1,
      "steps": 100000})"));
  JobDef b = a;
  b.seed = 2;
  b.steps = 300000;
  JobDef c = a;
  c.seed = 3;
  EXPECT_EQ(MeasuredOverEstimated({a, b, c}, {}), 0.0);
  // a at twice its estimate, b at its own: (2 Ea + Eb) / (Ea + Eb); c unmeasured, a zero ignored.
  const double ea = EstimatedSeconds(a), eb = EstimatedSeconds(b);
  const std::map<std::string, double> measured{{JobId(a), 2 * ea}, {JobId(b), eb}, {JobId(c), 0.0}};
  EXPECT_DOUBLE_EQ(MeasuredOverEstimated({a, b, c}, measured), (2 * ea + eb) / (ea + eb));
  EXPECT_DOUBLE_EQ(MeasuredOverEstimated({a}, measured), 2.0);
  EXPECT_EQ(MeasuredOverEstimated({c}, measured), 0.0);
}

// --- The shipped sweep files ----------------------------------------------------------------

// The product's sweeps (the demo, the paper's full sweeps, the method sweep) and those of the
// studies that run them (studies/*/sweeps; the model study's screens are not sweep files).
const std::vector<std::string> kSweepDirs = {std::string(STICKSLIP_SOURCE_DIR) + "/sweeps",
                                             std::string(STICKSLIP_SOURCE_DIR) + "/studies/paper_reduced/sweeps",
                                             std::string(STICKSLIP_SOURCE_DIR) + "/studies/method_reduced/sweeps",
                                             std::string(STICKSLIP_SOURCE_DIR) + "/studies/validation/sweeps",
                                             std::string(STICKSLIP_SOURCE_DIR) + "/studies/implicit_screen/sweeps"};

// The shipped sweep file NAME.json, in whichever of those folders holds it.
std::string SweepFile(const std::string& name) {
  for (const std::string& dir : kSweepDirs)
    if (std::filesystem::exists(dir + "/" + name + ".json")) return dir + "/" + name + ".json";
  ADD_FAILURE() << "no shipped sweep " << name << ".json";
  return kSweepDirs.front() + "/" + name + ".json";
}

// Single-core seconds of a sweep, and the wall time on `cores` cores when each core takes the
// longest job left (a bound good enough for "does it finish overnight").
double WallSeconds(const SweepDef& sweep, int cores) {
  std::vector<double> seconds;
  for (const JobDef& job : sweep.jobs) seconds.push_back(EstimatedSeconds(job));
  std::sort(seconds.rbegin(), seconds.rend());
  std::vector<double> busy(cores, 0.0);
  for (double s : seconds) *std::min_element(busy.begin(), busy.end()) += s;
  return *std::max_element(busy.begin(), busy.end());
}

TEST(SweepFiles, EveryShippedFileParses) {
  std::size_t sweeps = 0;
  for (const std::string& dir : kSweepDirs) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string path = entry.path().string();
      if (entry.path().extension() != ".json") continue;
      SCOPED_TRACE(path);
      // A single job for `stickslip run` may live here too; it is named *_job.json.
      if (path.size() >= 9 && path.compare(path.size() - 9, 9, "_job.json") == 0) {
        EXPECT_NO_THROW(ReadJobFile(path));
        continue;
      }
      try {
        const SweepDef def = ReadSweepFile(path);
        EXPECT_EQ(def.name + ".json", entry.path().filename().string()) << "name the file after the sweep";
        ++sweeps;
      } catch (const SweepError& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
  EXPECT_GE(sweeps, 14u);
}

TEST(SweepFiles, ThePapersSweepsHaveTheirIntendedJobs) {
  const std::map<std::string, std::size_t> jobs = {
      {"phi_frictional", 14 * 3},
      {"phi_frictional_reduced", 8 + 2 * 3},  // seeds 2-4 at 0.648 and 0.6691
      {"phi_frictionless", 14 * 3},
      {"phi_frictionless_reduced", 8 + 3},  // seeds 2-4 at 0.7724
      {"phi_frictionless_mu_s0", 3},
      {"mu_d", 14 * 3},
      {"mu_d_reduced", 8 + 2 * 2},  // seeds 2 and 3 at 0.02 and 0.05
      {"mu_s", 12 * 3},
      {"mu_s_reduced", 8},
      {"demo", 3 * 2},
      {"method", 420},
      {"method_reduced", 420},
      {"validation", (10 + 5 + 5) * 4},
      {"implicit_screen", 32}};
  for (const auto& [name, count] : jobs) {
    SCOPED_TRACE(name);
    const SweepDef def = ReadSweepFile(SweepFile(name));
    EXPECT_EQ(def.jobs.size(), count);
  }
}

TEST(SweepFiles, MethodSweepsPinTheReferenceToThePapersMethod) {
  // The chart measures against dt 0.001 and 100/100 iterations whatever the defaults are: both
  // method sweeps must say so themselves, in both regimes, with 10 seeds each.
  for (const char* name : {"method", "method_reduced"}) {
    SCOPED_TRACE(name);
    std::map<double, int> reference_runs;
    for (const JobDef& job : ReadSweepFile(SweepFile(name)).jobs) {
      const MethodDef& m = job.method;
      if (m.dt == 0.001 && m.velocity_iterations == 100 && m.position_iterations == 100 &&
          m.intruder_hold == IntruderHold::kJoint && !m.sleeping && m.restitution_threshold == 0.0)
        ++reference_runs[job.mu_d_pb];
      EXPECT_TRUE(std::abs(m.record_interval * m.dt - 0.1) < 1e-9 || (m.record_interval == 1 && m.dt >= 0.1))
          << "every run samples every 0.1 time units, or every step at a larger dt: dt " << m.dt;
    }
    EXPECT_EQ(reference_runs, (std::map<double, int>{{0.05, 10}, {0.36, 10}}));
  }
}

TEST(SweepFiles, ReducedSweepsFinishOvernightOnFourCores) {
  for (const char* name : {"phi_frictional_reduced", "phi_frictionless_reduced", "mu_d_reduced", "mu_s_reduced"}) {
    SCOPED_TRACE(name);
    const SweepDef def = ReadSweepFile(SweepFile(name));
    EXPECT_LT(WallSeconds(def, 4), 10 * 3600.0);
  }
}

TEST(SweepFiles, DemoTakesAFewMinutesOnTwoCores) {
  const SweepDef demo = ReadSweepFile(SweepFile("demo"));
  EXPECT_LT(WallSeconds(demo, 2), 180.0);
  EXPECT_LT(demo.analysis.skip_revolutions, 0.1);  // the demo is far shorter than a revolution
}

// The validation pairs every setting with the paper's method on the same packings: each of its
// three points runs the reference and its settings on seeds 1-4, for 1.5 revolutions, sampled
// every 0.1 time units; the stick-slip point runs all ten, the other two the five the fidelity
// issue names (reference, default, 10 iterations, no save points, free spin).
TEST(SweepFiles, ValidationPairsEverySettingWithTheReference) {
  std::map<std::pair<double, double>, std::map<std::string, std::set<std::uint64_t>>> seeds;
  int references = 0;
  for (const JobDef& job : ReadSweepFile(SweepFile("validation")).jobs) {
    const MethodDef& m = job.method;
    const bool reference = m.dt == 0.001 && m.velocity_iterations == 100 && m.position_iterations == 100 &&
                           m.basal_friction == BasalFrictionModel::kPaper && m.intruder_hold == IntruderHold::kJoint &&
                           m.intruder_spin == IntruderSpin::kFixed && !m.sleeping && m.restitution_threshold == 0.0;
    references += reference;
    nlohmann::json method = CanonicalJson(job);
    for (const char* physics : {"phi", "mu_d_pb", "mu_s_pb", "seed", "n_large", "n_small", "steps", "record_interval"})
      method.erase(physics);
    seeds[{job.phi, job.mu_d_pb}][method.dump()].insert(job.seed);
    EXPECT_NEAR(m.record_interval * m.dt, 0.1, 1e-9);
    EXPECT_NEAR(job.steps * m.dt, 1.5 * 2 * 3.14159265358979 / 0.00432, 0.01);
  }
  EXPECT_EQ(references, 3 * 4);
  ASSERT_EQ(seeds.size(), 3u);
  for (const auto& [point, settings] : seeds) {
    const bool stick_slip = point.first == 0.7724 && point.second == 0.36;
    EXPECT_EQ(settings.size(), stick_slip ? 10u : 5u) << point.first << " " << point.second;
    for (const auto& [method, s] : settings) EXPECT_EQ(s, (std::set<std::uint64_t>{1, 2, 3, 4})) << method;
  }
}

// The paper's frictionless base is mu_d_pb 0 with mu_s_pb 1.0 (Table II, Sec. IV), not a base
// that does nothing: found when the frictionless sweeps ran mu_s_pb 0. That reading stays as a
// named variant.
TEST(SweepFiles, FrictionlessBaseIsThePapers) {
  for (const char* name : {"phi_frictionless", "phi_frictionless_reduced"})
    for (const JobDef& job : ReadSweepFile(SweepFile(name)).jobs) {
      EXPECT_EQ(job.mu_d_pb, 0.0);
      EXPECT_EQ(job.mu_s_pb, 1.0);
    }
  for (const JobDef& job : ReadSweepFile(SweepFile("phi_frictionless_mu_s0")).jobs) {
    EXPECT_EQ(job.mu_d_pb, 0.0);
    EXPECT_EQ(job.mu_s_pb, 0.0);
  }
}

// A sweep behind a published result states its method itself, so a later change of the
// defaults cannot change its jobs (found when the default went from 100 to 5 velocity
// iterations and the paper's sweeps followed it silently).
TEST(SweepFiles, ThePapersSweepsPinEveryMethodSetting) {
  const std::vector<std::string> method_keys = {"dt",
                                                "velocity_iterations",
                                                "position_iterations",
                                                "basal_friction",
                                                "intruder_spin",
                                                "intruder_hold",
                                                "restitution_threshold",
                                                "sleeping",
                                                "continuous",
                                                "record_interval",
                                                "save_interval"};
  for (const char* name : {"phi_frictional", "phi_frictional_reduced", "phi_frictionless", "phi_frictionless_reduced",
                           "phi_frictionless_mu_s0", "mu_d", "mu_d_reduced", "mu_s", "mu_s_reduced"}) {
    SCOPED_TRACE(name);
    std::ifstream in(SweepFile(name));
    const nlohmann::json sweep = nlohmann::json::parse(in);
    for (const std::string& key : method_keys) EXPECT_TRUE(sweep["defaults"].contains(key)) << key;
  }
}

// status prints phi, mu and the iterations itself; the label names whatever else differs.
TEST(PointDifferences, NameOnlyTheKeysThatDifferBeyondTheShownOnes) {
  const std::vector<std::string> points = {
      R"({"phi": 0.7724, "velocity_iterations": 5, "save_interval": 100000, "intruder_spin": "fixed"})",
      R"({"phi": 0.7724, "velocity_iterations": 5, "save_interval": 0, "intruder_spin": "fixed"})",
      R"({"phi": 0.7724, "velocity_iterations": 5, "save_interval": 100000, "intruder_spin": "free"})",
      R"({"phi": 0.648, "velocity_iterations": 10, "save_interval": 100000, "intruder_spin": "fixed"})"};
  EXPECT_EQ(PointDifferences(points, {"phi", "velocity_iterations"}),
            (std::vector<std::string>{"intruder_spin=fixed save_interval=100000", "intruder_spin=fixed save_interval=0",
                                      "intruder_spin=free save_interval=100000",
                                      "intruder_spin=fixed save_interval=100000"}));
  // Points that differ only in shown keys get no label; a key one point lacks reads "-".
  EXPECT_EQ(PointDifferences({points[0], points[3]}, {"phi", "velocity_iterations"}),
            (std::vector<std::string>{"", ""}));
  EXPECT_EQ(PointDifferences({R"({"a": 1})", R"({})"}, {}), (std::vector<std::string>{"a=1", "a=-"}));
}

}  // namespace
}  // namespace ss
