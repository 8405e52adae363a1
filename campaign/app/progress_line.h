// A one-line progress display for a terminal: percent, simulated time, speed, time left.
#pragma once

#include <string>

#include "core/run.h"

namespace ss {

std::string FormatDuration(double seconds);  // "1h02m", "3m05s", "12s"
std::string ProgressLine(const RunProgress& p, double dt);

}  // namespace ss
