// When a held intruder lets go, from its first sample and from each save point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "analysis/stick_release.h"

namespace ss {
namespace {

// Recorded every 100 steps of dt 0.001: held until t = 30, then advancing at 0.011 rad per time
// unit; the force is the time, so a release's force says which sample it was.
struct RecordedRun {
  std::vector<std::int64_t> step;
  std::vector<double> time, theta, force;
};

RecordedRun HeldThenSlipping(std::int64_t first_step) {
  RecordedRun r;
  for (std::int64_t s = first_step; s <= 60000; s += 100) {
    const double t = 0.001 * static_cast<double>(s);
    r.step.push_back(s);
    r.time.push_back(t);
    r.theta.push_back(1.0 + (t > 30.0 ? 0.011 * (t - 30.0) : 0.0));
    r.force.push_back(t);
  }
  return r;
}

TEST(ReleasesFromSavePoints, FromTheFirstSampleAndEverySavePoint) {
  const RecordedRun r = HeldThenSlipping(0);
  const auto releases = ReleasesFromSavePoints(r.step, r.time, r.theta, r.force, 20000);
  ASSERT_EQ(releases.size(), 4u);  // t = 0, 20, 40, 60
  EXPECT_DOUBLE_EQ(releases[0].start, 0.0);
  EXPECT_DOUBLE_EQ(releases[1].start, 20.0);
  // Held until 30, past 0.05 rad 4.55 time units later.
  EXPECT_NEAR(releases[0].time, 34.6, 1e-9);
  EXPECT_DOUBLE_EQ(releases[0].force, releases[0].time);
  EXPECT_NEAR(releases[1].time, 34.6, 1e-9);
  // From 40 it slips on: 0.05 rad takes 4.55 time units.
  EXPECT_NEAR(releases[2].time, 44.6, 1e-9);
  // From the last sample nothing follows.
  EXPECT_TRUE(std::isnan(releases[3].time));
  EXPECT_TRUE(std::isnan(releases[3].force));
}

TEST(ReleasesFromSavePoints, AContinuationStartsAtItsOwnSavePointAndWithoutSavesThereIsOneStart) {
  const RecordedRun r = HeldThenSlipping(20000);
  const auto releases = ReleasesFromSavePoints(r.step, r.time, r.theta, r.force, 20000);
  ASSERT_EQ(releases.size(), 3u);  // its first sample (step 20000), then 40000 and 60000
  EXPECT_DOUBLE_EQ(releases[0].start, 20.0);
  EXPECT_DOUBLE_EQ(releases[1].start, 40.0);
  EXPECT_EQ(ReleasesFromSavePoints(r.step, r.time, r.theta, r.force, 0).size(), 1u);
  EXPECT_TRUE(ReleasesFromSavePoints({}, {}, {}, {}, 20000).empty());
}

TEST(ReleasesFromSavePoints, AnIntruderThatNeverAdvancesIsNotReleased) {
  RecordedRun r = HeldThenSlipping(0);
  for (double& x : r.theta) x = 2.0 - 0.001 * x;  // drifting back a little
  for (const StickRelease& s : ReleasesFromSavePoints(r.step, r.time, r.theta, r.force, 20000))
    EXPECT_TRUE(std::isnan(s.time));
}

}  // namespace
}  // namespace ss
