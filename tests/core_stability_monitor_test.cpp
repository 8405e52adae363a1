// Each monitor's reason code, checked against a monitor that really tripped
// (core/stability_monitor.cpp). The code is stored as text beside the run (campaign's RunOutcome).
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/stability_monitor.h"
#include "test_scenes.h"

namespace ss {
namespace {

// A lone grain at (x, y) in the small cell, and the monitors' verdict on it.
StabilityVerdict Verdict(double x, double y, const std::function<void(Simulation&)>& disturb) {
  Simulation sim(test::SmallJob(), {{x, y, 0.5}});
  disturb(sim);
  return CheckStability(sim, sim.Measure());
}

TEST(StabilityMonitor, EveryMonitorGetsItsCode) {
  const auto code = [](const StabilityVerdict& v) { return std::string(ToString(v.what)); };
  const StabilityVerdict calm = Verdict(0.0, 5.5, [](Simulation&) {});
  EXPECT_EQ(code(calm), "none") << "the undisturbed scene is stable";
  EXPECT_EQ(calm.message, "");
  EXPECT_EQ(code(Verdict(0.0, 5.5, [](Simulation& s) { s.scene().grains[0]->SetLinearVelocity({NAN, 0.0f}); })), "nan");
  EXPECT_EQ(code(Verdict(0.0, 5.5,
                         [](Simulation& s) {
                           s.scene().intruder->SetTransform({8.0f, 0.0f}, 0.0f);
                         })),
            "radius");
  EXPECT_EQ(code(Verdict(0.0, 2.0, [](Simulation&) {})), "escaped");  // inside the inner ring

  JobDef job = test::SmallJob(0.75, 3, 300);
  job.monitor.max_overlap = 1e-6;  // no packing meets it: the first check trips
  const RunOutput out = RunJob(job);
  ASSERT_EQ(out.status, RunStatus::kUnstable);
  EXPECT_EQ(out.reason_code, "overlap") << out.reason;
  EXPECT_NE(out.reason.find("overlap"), std::string::npos);
}

}  // namespace
}  // namespace ss
