// Statuses and reason codes as stored text. Each reason code is checked against a monitor that
// really tripped (core/stability_monitor.cpp), so a reworded monitor message fails here rather
// than being stored as the catch-all "unstable".
#include <gtest/gtest.h>

#include <cmath>

#include "campaign/spec/run_outcome.h"
#include "core/stability_monitor.h"
#include "test_scenes.h"

namespace ss {
namespace {

TEST(RunOutcomeTest, StatusTextRoundTrips) {
  for (RunStatus status : {RunStatus::kDone, RunStatus::kFailed, RunStatus::kUnstable})
    EXPECT_EQ(ParseRunStatus(ToString(status)), status);
  EXPECT_FALSE(ParseRunStatus("interrupted"));
  EXPECT_FALSE(ParseRunStatus("Done"));
}

TEST(RunOutcomeTest, DoneAndFailedRunsHaveTheirOwnCodes) {
  EXPECT_EQ(ReasonCode(RunStatus::kDone, ""), "none");
  EXPECT_EQ(ReasonCode(RunStatus::kFailed, "h5: cannot create file"), "exception");
  EXPECT_EQ(ReasonCode(RunStatus::kUnstable, "something new"), "unstable");
}

// A lone grain at (x, y) in the small cell, and the monitors' verdict on it.
std::string Verdict(double x, double y, const std::function<void(Simulation&)>& disturb) {
  Simulation sim(test::SmallJob(), {{x, y, 0.5}});
  disturb(sim);
  return CheckStability(sim, sim.Measure());
}

TEST(RunOutcomeTest, EveryMonitorGetsItsCode) {
  const auto code = [](const std::string& reason) { return ReasonCode(RunStatus::kUnstable, reason); };
  EXPECT_EQ(Verdict(0.0, 5.5, [](Simulation&) {}), "") << "the undisturbed scene is stable";
  EXPECT_EQ(code(Verdict(0.0, 5.5, [](Simulation& s) { s.scene().grains[0]->SetLinearVelocity({NAN, 0.0f}); })), "nan");
  EXPECT_EQ(code(Verdict(0.0, 5.5, [](Simulation& s) { s.scene().intruder->SetTransform({8.0f, 0.0f}, 0.0f); })),
            "radius");
  EXPECT_EQ(code(Verdict(0.0, 2.0, [](Simulation&) {})), "escaped");  // inside the inner ring

  JobDef job = test::SmallJob(0.75, 3, 300);
  job.monitor.max_overlap = 1e-6;  // no packing meets it: the first check trips
  const RunOutput out = RunJob(job);
  ASSERT_EQ(out.status, RunStatus::kUnstable);
  EXPECT_EQ(code(out.reason), "overlap") << out.reason;
}

}  // namespace
}  // namespace ss
