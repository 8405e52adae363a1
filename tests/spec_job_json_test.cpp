#include <gtest/gtest.h>

#include "campaign/spec/analysis_json.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/json_values.h"

namespace ss {
namespace {

using json = nlohmann::json;

json ValidJob() { return {{"phi", 0.7724}, {"mu_d_pb", 0.36}, {"mu_s_pb", 1.0}, {"seed", 3}, {"steps", 1000}}; }

// The problems reported for a job, as text.
std::string ProblemsOf(const json& j) {
  try {
    JobFromJson(j);
  } catch (const JobError& e) {
    return e.what();
  }
  return "";
}

// The problems reported for a job with one change.
std::string ProblemsWith(const std::string& key, const json& value) {
  json j = ValidJob();
  if (value.is_null())
    j.erase(key);
  else
    j[key] = value;
  return ProblemsOf(j);
}

TEST(JobJson, DefaultsAreThePapersButFiveVelocityIterations) {
  const JobDef job = JobFromJson(ValidJob());
  EXPECT_EQ(job.counts.large, 292);
  EXPECT_EQ(job.counts.small, 805);
  EXPECT_EQ(job.method.dt, 0.001);
  EXPECT_EQ(job.method.velocity_iterations, 5);  // the method campaign's choice
  EXPECT_EQ(job.method.position_iterations, 100);
  EXPECT_EQ(job.method.record_interval, 100);
  EXPECT_EQ(job.method.intruder_hold, IntruderHold::kJoint);
  EXPECT_EQ(job.method.intruder_spin, IntruderSpin::kFixed);
  EXPECT_EQ(job.method.basal_friction, BasalFrictionModel::kPaper);
}

TEST(JobJson, ModelOptionsAreReadByName) {
  json j = ValidJob();
  j["intruder_spin"] = "free";
  j["basal_friction"] = "implicit";
  const JobDef job = JobFromJson(j);
  EXPECT_EQ(job.method.intruder_spin, IntruderSpin::kFree);
  EXPECT_EQ(job.method.basal_friction, BasalFrictionModel::kImplicit);
  EXPECT_EQ(CanonicalJson(job)["intruder_spin"], "free");
  EXPECT_EQ(CanonicalJson(job)["basal_friction"], "implicit");
}

TEST(JobJson, RevolutionsBecomeSteps) {
  json j = ValidJob();
  j.erase("steps");
  j["revolutions"] = 2;
  EXPECT_EQ(JobFromJson(j).steps, 2 * 1454441);
  j["dt"] = 0.002;
  EXPECT_EQ(JobFromJson(j).steps, 1454441);
}

TEST(JobJson, RecordEveryBecomesARecordIntervalInSteps) {
  json j = ValidJob();
  j["record_every"] = 0.1;
  const JobDef job = JobFromJson(j);
  EXPECT_EQ(job.method.record_interval, 100);
  EXPECT_EQ(JobId(job), JobId(JobFromJson(ValidJob()))) << "the same sampling is the same job";
  j["dt"] = 0.02;
  EXPECT_EQ(JobFromJson(j).method.record_interval, 5);
  j["dt"] = 0.5;  // a sample every step where dt is longer than the interval
  EXPECT_EQ(JobFromJson(j).method.record_interval, 1);
}

TEST(JobJson, EveryBadFieldIsRejectedByName) {
  EXPECT_NE(ProblemsWith("record_every", 0).find("record_every: must be > 0"), std::string::npos);
  EXPECT_NE(ProblemsWith("record_every", "often").find("record_every: expected a number"), std::string::npos);
  json both = ValidJob();
  both["record_every"] = 0.1;
  both["record_interval"] = 100;
  EXPECT_NE(ProblemsOf(both).find("record_every/record_interval: give at most one"), std::string::npos);
  EXPECT_NE(ProblemsWith("bogus", 1).find("bogus: unknown key"), std::string::npos);
  EXPECT_NE(ProblemsWith("phi", "high").find("phi: expected a number"), std::string::npos);
  EXPECT_NE(ProblemsWith("phi", nullptr).find("phi: missing"), std::string::npos);
  EXPECT_NE(ProblemsWith("seed", -1).find("seed: expected a non-negative integer"), std::string::npos);
  EXPECT_NE(ProblemsWith("seed", 1.5).find("seed:"), std::string::npos);
  EXPECT_NE(ProblemsWith("mu_d_pb", 1.5).find("mu_d_pb: mu_d_pb (1.5) must not exceed mu_s_pb"), std::string::npos);
  EXPECT_NE(ProblemsWith("phi", 0.9).find("phi: packing fraction"), std::string::npos);
  EXPECT_NE(ProblemsWith("dt", 0).find("dt: must be > 0"), std::string::npos);
  EXPECT_NE(ProblemsWith("dt", -0.001).find("dt: must be > 0"), std::string::npos);
  EXPECT_NE(ProblemsWith("steps", 0).find("steps: run length must be positive"), std::string::npos);
  EXPECT_NE(ProblemsWith("steps", nullptr).find("steps/revolutions"), std::string::npos);
  EXPECT_NE(ProblemsWith("revolutions", 2).find("steps/revolutions: give exactly one"), std::string::npos);
  EXPECT_NE(ProblemsWith("velocity_iterations", 0).find("velocity_iterations:"), std::string::npos);
  EXPECT_NE(ProblemsWith("position_iterations", 2.5).find("position_iterations: expected an integer"),
            std::string::npos);
  EXPECT_NE(ProblemsWith("record_interval", 0).find("record_interval:"), std::string::npos);
  EXPECT_NE(ProblemsWith("snapshot_interval", -1).find("snapshot_interval:"), std::string::npos);
  EXPECT_NE(ProblemsWith("restitution_threshold", -1).find("restitution_threshold:"), std::string::npos);
  EXPECT_NE(ProblemsWith("sleeping", 1).find("sleeping: expected true or false"), std::string::npos);
  EXPECT_NE(ProblemsWith("intruder_hold", "arm").find("intruder_hold: expected \"joint\" or \"spring\""),
            std::string::npos);
  EXPECT_NE(ProblemsWith("intruder_spin", true).find("intruder_spin: expected \"fixed\" or \"free\""),
            std::string::npos);
  EXPECT_NE(ProblemsWith("basal_friction", "explicit").find("basal_friction: expected \"paper\" or \"implicit\""),
            std::string::npos);
  EXPECT_NE(ProblemsWith("radial_stiffness", -3).find("radial_stiffness:"), std::string::npos);
  EXPECT_NE(ProblemsWith("max_overlap", 0).find("max_overlap:"), std::string::npos);
  EXPECT_NE(ProblemsWith("cell", json{{"inner", {{"radius", -1}}}}).find("cell.inner"), std::string::npos);
  EXPECT_NE(ProblemsWith("cell", json{{"middle", 1}}).find("cell.middle: unknown key"), std::string::npos);
}

// The bug: an integer out of its field's range was converted anyway: 4294967297 velocity
// iterations became 1, and 1e308 steps whatever the float-to-int conversion made of it.
TEST(JobJson, IntegersOutOfRangeAreRefusedNotWrapped) {
  EXPECT_NE(ProblemsWith("velocity_iterations", 4294967297LL).find("velocity_iterations: expected an integer"),
            std::string::npos);
  EXPECT_NE(ProblemsWith("steps", 1e308).find("steps: expected an integer"), std::string::npos);
  EXPECT_NE(ProblemsWith("steps", json::parse("18446744073709551615")).find("steps: expected an integer"),
            std::string::npos);
  EXPECT_EQ(ProblemsWith("steps", 2000.0), "");  // a whole number written as a float is fine
  EXPECT_EQ(JobFromJson(ValidJob()).steps, 1000);
  std::vector<std::string> problems;
  AnalysisFromJson(json{{"velocity_bins", 4294967297LL}}, problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("analysis.velocity_bins: expected an integer", 0), 0u) << problems[0];
}

TEST(JobJson, AllProblemsAreReportedAtOnce) {
  json j = ValidJob();
  j["bogus"] = 1;
  j["dt"] = "x";
  j["mu_d_pb"] = 2.0;
  try {
    JobFromJson(j);
    FAIL() << "accepted a bad job";
  } catch (const JobError& e) {
    EXPECT_EQ(e.problems().size(), 3u) << e.what();
  }
}

TEST(JobJson, IdIsStableAndCoversWhatChangesTheResult) {
  const JobDef a = JobFromJson(ValidJob());
  EXPECT_EQ(JobId(a), JobId(JobFromJson(ValidJob())));
  EXPECT_EQ(JobId(a).size(), 16u);
  // The canonical form holds resolved values, so the same job written two ways has one id.
  json by_revolutions = ValidJob();
  by_revolutions.erase("steps");
  by_revolutions["revolutions"] = 1;
  json by_steps = ValidJob();
  by_steps["steps"] = 1454441;
  EXPECT_EQ(JobId(JobFromJson(by_revolutions)), JobId(JobFromJson(by_steps)));
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, json>>{{"seed", 4},
                                                 {"phi", 0.7619},
                                                 {"mu_d_pb", 0.1},
                                                 {"dt", 0.002},
                                                 {"velocity_iterations", 10},
                                                 {"sleeping", true},
                                                 {"restitution_threshold", 1.0},
                                                 {"record_interval", 50},
                                                 {"intruder_spin", "free"},
                                                 {"basal_friction", "implicit"},
                                                 {"stopped_grain_spin", "zeroed"},
                                                 {"friction_mixing", "fixtures"},
                                                 {"cell", json{{"inner", {{"placement", "centre"}}}}}}) {
    json j = ValidJob();
    j[key] = value;
    EXPECT_NE(JobId(JobFromJson(j)), JobId(a)) << key;
  }
}

// The model study's keys (README, "The model") change the id only when set away from what the
// model did before they existed: every job stored before them keeps its id. Pinned here: this
// job's id as every earlier build computed it.
TEST(JobJson, KeysAddedLaterLeaveEarlierIdsAsTheyWere) {
  json j = ValidJob();
  const std::string before = "bc0ed4aee9193fcb";
  EXPECT_EQ(JobId(JobFromJson(j)), before);
  j["bullets"] = false;
  j["stopped_grain_spin"] = "kept";
  j["friction_mixing"] = "pairs";
  j["cell"] = {{"inner", {{"placement", "base"}}}, {"outer", {{"placement", "base"}}}};
  EXPECT_EQ(JobId(JobFromJson(j)), before);
  EXPECT_FALSE(CanonicalJson(JobFromJson(j)).contains("bullets"));
  json bullets = ValidJob();
  bullets["continuous"] = true;
  json continuous_only = bullets;
  bullets["bullets"] = true;
  EXPECT_NE(JobId(JobFromJson(bullets)), JobId(JobFromJson(continuous_only)));
}

TEST(JobJson, ModelStudyKeysAreReadByNameAndCheckedTogether) {
  json j = ValidJob();
  j["continuous"] = true;
  j["bullets"] = true;
  j["stopped_grain_spin"] = "zeroed";
  j["friction_mixing"] = "fixtures";
  j["cell"] = {{"inner", {{"placement", "centre"}}}};
  const JobDef job = JobFromJson(j);
  EXPECT_TRUE(job.method.bullets);
  EXPECT_EQ(job.method.stopped_grain_spin, StoppedGrainSpin::kZeroed);
  EXPECT_EQ(job.method.friction_mixing, FrictionMixing::kFixtures);
  EXPECT_EQ(job.cell.inner.placement, RingPlacement::kCentre);
  EXPECT_EQ(job.cell.outer.placement, RingPlacement::kBase);
  EXPECT_EQ(job.counts.large, 292) << "either reading is the paper's cell: Table I's counts";
  EXPECT_EQ(CanonicalJson(job)["cell"]["inner"]["placement"], "centre");
  EXPECT_EQ(CanonicalJson(JobFromJson(CanonicalJson(job))), CanonicalJson(job));
  EXPECT_NE(ProblemsWith("bullets", true).find("bullets: needs continuous true"), std::string::npos);
  EXPECT_NE(ProblemsWith("stopped_grain_spin", "none").find("stopped_grain_spin: expected \"kept\" or \"zeroed\""),
            std::string::npos);
  EXPECT_NE(ProblemsWith("friction_mixing", "max").find("friction_mixing: expected \"pairs\" or \"fixtures\""),
            std::string::npos);
  EXPECT_NE(ProblemsWith("cell", json{{"outer", {{"placement", "apex"}}}}).find("cell.outer.placement: expected"),
            std::string::npos);
  json implicit = ValidJob();
  implicit["basal_friction"] = "implicit";
  implicit["stopped_grain_spin"] = "zeroed";
  EXPECT_NE(ProblemsOf(implicit).find("stopped_grain_spin: applies to the paper's basal rule only"), std::string::npos);
}

TEST(JobJson, CanonicalJsonRoundTrips) {
  json j = ValidJob();
  j["intruder_hold"] = "spring";
  j["snapshot_interval"] = 500;
  const JobDef a = JobFromJson(j);
  const JobDef b = JobFromJson(CanonicalJson(a));
  EXPECT_EQ(CanonicalJson(a), CanonicalJson(b));
}

}  // namespace
}  // namespace ss
