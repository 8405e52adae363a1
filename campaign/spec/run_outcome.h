// A run's outcome as stored text: its status (core/series.h's RunStatus) and, beside the
// human-readable reason, a machine-readable reason code that readers can filter on.
#pragma once

#include <optional>
#include <string>

#include "core/series.h"

namespace ss {

// "done", "failed" or "unstable" back to the status; nothing for any other text.
std::optional<RunStatus> ParseRunStatus(const std::string& text);

// "none" for a done run and "exception" for a failed one (a run that threw). For an unstable
// run, the monitor that tripped (core/stability_monitor.cpp): "nan", "radius" (the intruder off
// its circle), "escaped" (a grain outside the channel) or "overlap"; "unstable" for a message
// of any other form.
std::string ReasonCode(RunStatus status, const std::string& reason);

}  // namespace ss
