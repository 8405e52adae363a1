#include "campaign/spec/run_outcome.h"

namespace ss {

std::optional<RunStatus> ParseRunStatus(const std::string& text) {
  for (RunStatus status : {RunStatus::kDone, RunStatus::kFailed, RunStatus::kUnstable})
    if (text == ToString(status)) return status;
  return std::nullopt;
}

std::string ReasonCode(RunStatus status, const std::string& reason) {
  if (status == RunStatus::kDone) return "none";
  if (status == RunStatus::kFailed) return "exception";
  // CheckStability's messages begin with what tripped; tests/campaign_run_outcome_test.cpp
  // makes each monitor trip for real, so a reworded message fails there, not here silently.
  const auto starts = [&](const char* prefix) { return reason.rfind(prefix, 0) == 0; };
  if (starts("NaN")) return "nan";
  if (starts("intruder ")) return "radius";
  if (starts("grain ")) return "escaped";
  if (starts("overlap ")) return "overlap";
  return "unstable";
}

}  // namespace ss
