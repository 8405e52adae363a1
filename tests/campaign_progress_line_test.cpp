// The campaign's progress line: its time left is at this session's speed.
#include <gtest/gtest.h>

#include "campaign/app/progress_line.h"

namespace ss {
namespace {

TEST(ProgressLineTest, TimeLeftCountsOnlyWhatThisSessionComputed) {
  // 100 s in, 80% done, of which 60% came from a checkpoint: 20% per 100 s, 20% left.
  CampaignProgress p;
  p.elapsed_seconds = 100;
  p.fraction_done = 0.8;
  p.fraction_this_session = 0.2;
  const std::string line = CampaignProgressLine(p);
  EXPECT_NE(line.find("| left 1m40s"), std::string::npos) << line;
  p.fraction_this_session = 0.0;  // nothing computed yet: no speed to go by
  EXPECT_NE(CampaignProgressLine(p).find("| left ?"), std::string::npos);
}

TEST(ProgressLineTest, TimeLeftIsNeverLessThanTheSlowestRunningJobNeeds) {
  // 100 s in, 80% done by cost: the share says 25 s left, but the one job still running needs
  // 10 min at its own speed, the other ranks having nothing left to do.
  CampaignProgress p;
  p.elapsed_seconds = 100;
  p.fraction_done = p.fraction_this_session = 0.8;
  p.slowest_job_seconds_left = 600;
  EXPECT_NE(CampaignProgressLine(p).find("| left 10m00s"), std::string::npos) << CampaignProgressLine(p);
  p.slowest_job_seconds_left = 5;  // the share's 25 s is then the longer
  EXPECT_NE(CampaignProgressLine(p).find("| left 25s"), std::string::npos) << CampaignProgressLine(p);
  p.fraction_this_session = 0.0;  // no share to go by: the job's own speed still tells
  EXPECT_NE(CampaignProgressLine(p).find("| left 5s"), std::string::npos) << CampaignProgressLine(p);
}

TEST(ProgressLineTest, DurationsReadAsHoursMinutesSeconds) {
  EXPECT_EQ(FormatDuration(12), "12s");
  EXPECT_EQ(FormatDuration(185), "3m05s");
  EXPECT_EQ(FormatDuration(3720), "1h02m");
  EXPECT_EQ(FormatDuration(-1), "?");
}

}  // namespace
}  // namespace ss
