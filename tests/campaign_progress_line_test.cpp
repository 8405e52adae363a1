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

TEST(ProgressLineTest, DurationsReadAsHoursMinutesSeconds) {
  EXPECT_EQ(FormatDuration(12), "12s");
  EXPECT_EQ(FormatDuration(185), "3m05s");
  EXPECT_EQ(FormatDuration(3720), "1h02m");
  EXPECT_EQ(FormatDuration(-1), "?");
}

}  // namespace
}  // namespace ss
