// Statuses and reason codes as stored text. That each monitor's code is the one it stores is
// checked where the monitors are, against a monitor that really tripped
// (core_stability_monitor_test.cpp): it takes a Box2D world, which only core's tests may touch.
#include <gtest/gtest.h>

#include "campaign/spec/run_outcome.h"

namespace ss {
namespace {

TEST(RunOutcomeTest, StatusTextRoundTrips) {
  for (RunStatus status : {RunStatus::kDone, RunStatus::kFailed, RunStatus::kUnstable})
    EXPECT_EQ(ParseRunStatus(ToString(status)), status);
  EXPECT_FALSE(ParseRunStatus("interrupted"));
  EXPECT_FALSE(ParseRunStatus("Done"));
}

TEST(RunOutcomeTest, RunsStoredWithoutACodeGetOneFromTheirStatus) {
  EXPECT_EQ(LegacyReasonCode(RunStatus::kDone), "none");
  EXPECT_EQ(LegacyReasonCode(RunStatus::kFailed), "exception");
  EXPECT_EQ(LegacyReasonCode(RunStatus::kUnstable), "unstable");
}

}  // namespace
}  // namespace ss
