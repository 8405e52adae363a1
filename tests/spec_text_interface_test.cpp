// Spec's public headers give and take text and structs, so that nlohmann-json stays spec's own
// (tests/dependency_fence.py). Each function here replaced JSON values handled by the store, the
// scheduler or the app; each is held to what those callers computed from the values before.
#include <gtest/gtest.h>

#include "campaign/spec/analysis_json.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/job_message.h"
#include "campaign/spec/json_values.h"
#include "campaign/spec/parameter_point.h"
#include "campaign/spec/sweep.h"

namespace ss {
namespace {

using json = nlohmann::json;

JobDef Job() {
  return JobFromJson({{"phi", 0.7724}, {"mu_d_pb", 0.36}, {"mu_s_pb", 1.0}, {"seed", 3}, {"steps", 1000}});
}

const char* kSweep = R"({"name": "t", "defaults": {"mu_d_pb": 0.36, "mu_s_pb": 1.0, "steps": 1000}, "seeds": 2,
                         "grids": [{"phi": [0.7, 0.8]}], "analysis": {"force_bins": 9}})";

TEST(SpecText, CanonicalAndPointTextsAreTheValuesDumped) {
  const JobDef job = Job();
  EXPECT_EQ(CanonicalJsonText(job), CanonicalJson(job).dump());
  EXPECT_EQ(PointJsonText(job), PointJson(job).dump());
  EXPECT_EQ(JobFromJsonText(CanonicalJsonText(job)).seed, 3u);
  EXPECT_EQ(CanonicalJsonText(JobFromJsonText(CanonicalJsonText(job))), CanonicalJsonText(job));
}

// The run file's attributes, one per scalar of the canonical job, in key order, as run_file.cpp
// read them off the JSON value: booleans as 0/1, integers, numbers, strings; the cell left out.
TEST(SpecText, CanonicalScalarsAreTheTopLevelScalarsInKeyOrder) {
  JobDef job = Job();
  job.method.sleeping = true;
  const json canonical = CanonicalJson(job);
  const std::vector<CanonicalScalar> scalars = CanonicalScalars(job);
  ASSERT_EQ(scalars.size(), canonical.size() - 1);  // all but "cell"
  auto it = canonical.begin();
  for (const CanonicalScalar& s : scalars) {
    if (it.key() == "cell") ++it;
    EXPECT_EQ(s.key, it.key());
    switch (s.kind) {
      case CanonicalScalar::Kind::kFlag: EXPECT_EQ(s.integer, it.value().get<bool>() ? 1 : 0); break;
      case CanonicalScalar::Kind::kInteger: EXPECT_EQ(s.integer, it.value().get<std::int64_t>()); break;
      case CanonicalScalar::Kind::kNumber: EXPECT_EQ(s.number, it.value().get<double>()); break;
      case CanonicalScalar::Kind::kText: EXPECT_EQ(s.text, it.value().get<std::string>()); break;
    }
    ++it;
  }
  const auto find = [&](const std::string& key) {
    return *std::find_if(scalars.begin(), scalars.end(), [&](const CanonicalScalar& s) { return s.key == key; });
  };
  EXPECT_EQ(find("sleeping").kind, CanonicalScalar::Kind::kFlag);
  EXPECT_EQ(find("sleeping").integer, 1);
  EXPECT_EQ(find("seed").kind, CanonicalScalar::Kind::kInteger);
  EXPECT_EQ(find("seed").integer, 3);
  EXPECT_EQ(find("phi").kind, CanonicalScalar::Kind::kNumber);
  EXPECT_EQ(find("phi").number, 0.7724);
  EXPECT_EQ(find("basal_friction").kind, CanonicalScalar::Kind::kText);
  EXPECT_EQ(find("basal_friction").text, "paper");
}

TEST(SpecText, SameCellComparesTheRingsAndTheOrbitOnly) {
  const JobDef a = Job();
  JobDef b = a;
  b.phi = 0.648;
  b.seed = 9;
  EXPECT_TRUE(SameCell(a, b));
  b.cell.intruder_orbit_radius += 0.5;
  EXPECT_FALSE(SameCell(a, b));
  b = a;
  b.cell.outer.count += 1;
  EXPECT_FALSE(SameCell(a, b));
}

// The master's message to a worker, byte for byte as the scheduler built it from JSON values.
TEST(SpecText, JobMessageIsTheSchedulersTextAndRoundTrips) {
  JobMessage message{Job(), AnalysisDef{}, 120.0, 14.5};
  message.analysis.force_bins = 9;
  json before = {
      {"analysis", AnalysisToJson(message.analysis)}, {"checkpoint_seconds", 120.0}, {"keep_states_every", 14.5}};
  before["job"] = CanonicalJson(message.job);
  EXPECT_EQ(JobMessageText(message), before.dump());
  const JobMessage back = ParseJobMessage(JobMessageText(message));
  EXPECT_EQ(CanonicalJsonText(back.job), CanonicalJsonText(message.job));
  EXPECT_TRUE(SameAnalysis(back.analysis, message.analysis));
  EXPECT_EQ(back.checkpoint_seconds, 120.0);
  EXPECT_EQ(back.keep_states_every, 14.5);
}

TEST(SpecText, AnalysisKeysAreTheBlocksKeysInOrder) {
  const json defaults = AnalysisToJson(AnalysisDef{});
  std::vector<std::string> keys;
  for (const auto& item : defaults.items()) keys.push_back(item.key());
  EXPECT_EQ(AnalysisKeys(), keys);
  EXPECT_EQ(AnalysisKeys().size(), 11u);
  EXPECT_EQ(AnalysisKeys().front(), "force_bins");
}

TEST(SpecText, SameAnalysisIsEveryFieldEqual) {
  AnalysisDef a, b;
  EXPECT_TRUE(SameAnalysis(a, b));
  b.omega_threshold *= 2;
  EXPECT_FALSE(SameAnalysis(a, b));
  b = a;
  b.force_bins += 1;
  EXPECT_FALSE(SameAnalysis(a, b));
}

// As reanalysis.cpp did: the sweep's block, then each given key's value over it.
TEST(SpecText, AnalysisWithChangesIsTheSweepsBlockWithTheGivenKeysOverIt) {
  AnalysisChanges changes;
  changes.values.velocity_bins = 7;
  changes.values.force_bins = 3;  // not given: the sweep's 9 stays
  changes.keys = {"velocity_bins"};
  std::vector<std::string> problems;
  const AnalysisDef def = AnalysisWithChanges(kSweep, changes, problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(def.force_bins, 9);
  EXPECT_EQ(def.velocity_bins, 7);
  EXPECT_EQ(def.omega_threshold, AnalysisDef{}.omega_threshold);
  // No sweep (a run file): the defaults, then the changes.
  const AnalysisDef run_file = AnalysisWithChanges("", changes, problems);
  EXPECT_EQ(run_file.force_bins, AnalysisDef{}.force_bins);
  EXPECT_EQ(run_file.velocity_bins, 7);
  // A sweep text whose block is bad says so as AnalysisFromJson does.
  AnalysisWithChanges(R"({"analysis": {"velocity_bins": "many"}})", {}, problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], R"(analysis.velocity_bins: expected an integer, got "many")");
}

// As reanalysis.cpp did: every key of the block written, velocity_frame_interval only where it
// is not 0 (so an archive re-analysed again under the same settings keeps its text and hash).
TEST(SpecText, SweepWithAnalysisWritesTheWholeBlock) {
  const SweepDef sweep = ParseSweepText(kSweep);
  AnalysisDef other = sweep.analysis;
  other.force_bins = 11;
  const SweepDef changed = SweepWithAnalysis(sweep.canonical_text, other);
  EXPECT_EQ(changed.analysis.force_bins, 11);
  EXPECT_NE(changed.hash, sweep.hash);
  EXPECT_EQ(changed.jobs.size(), sweep.jobs.size());
  json block = AnalysisToJson(other);
  block.erase("velocity_frame_interval");
  EXPECT_EQ(json::parse(changed.canonical_text)["analysis"], block);
  const SweepDef again = SweepWithAnalysis(changed.canonical_text, changed.analysis);
  EXPECT_EQ(again.canonical_text, changed.canonical_text);
  EXPECT_EQ(again.hash, changed.hash);
  other.velocity_frame_interval = 0.55368;
  EXPECT_EQ(json::parse(SweepWithAnalysis(sweep.canonical_text, other).canonical_text)["analysis"].at(
                "velocity_frame_interval"),
            0.55368);
}

TEST(SpecText, SweepDifferencesListEachOperation) {
  const SweepDef before = ParseSweepText(kSweep);
  json after = json::parse(before.canonical_text);
  after["grids"][0]["phi"][1] = 0.75;
  after["grids"][0]["phi"].push_back(0.8);
  after["defaults"]["steps"] = 2000;
  EXPECT_EQ(SweepDifferences(before.canonical_text, after.dump()),
            "  replace /defaults/steps: 1000 -> 2000\n"
            "  replace /grids/0/phi/1: 0.8 -> 0.75\n"
            "  add /grids/0/phi/- -> 0.8\n");
  EXPECT_EQ(SweepDifferences(before.canonical_text, before.canonical_text), "");
}

}  // namespace
}  // namespace ss
