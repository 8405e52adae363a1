// A run's outcome as stored text: its status (core/series.h's RunStatus) and, beside the
// human-readable reason, a machine-readable reason code that readers can filter on.
#pragma once

#include <optional>
#include <string>

#include "core/series.h"

namespace ss {

// "done", "failed" or "unstable" back to the status; nothing for any other text.
std::optional<RunStatus> ParseRunStatus(const std::string& text);

// The reason code of a run stored before runs carried one (core/stability_monitor.h gives it
// since): "none" for a done run, "exception" for a failed one, "unstable" for an unstable one
// whose monitor is not known.
std::string LegacyReasonCode(RunStatus status);

}  // namespace ss
