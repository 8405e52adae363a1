// One-line progress displays: a run's on a terminal (percent, simulated time, speed, time left)
// and a campaign's in its log (jobs by state, each running job's percent, time left).
#pragma once

#include <string>

#include "campaign/exec/scheduler.h"
#include "core/run.h"

namespace ss {

std::string FormatDuration(double seconds);  // "1h02m", "3m05s", "12s"
std::string ProgressLine(const RunProgress& p, double dt);
// "progress [1h02m] done 3  failed 0  running 2  pending 5  0c6f8d 42%  506c84  7% | left 2h10m"
std::string CampaignProgressLine(const CampaignProgress& p);

}  // namespace ss
