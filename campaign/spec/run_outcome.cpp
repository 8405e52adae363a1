#include "campaign/spec/run_outcome.h"

namespace ss {

std::optional<RunStatus> ParseRunStatus(const std::string& text) {
  for (RunStatus status : {RunStatus::kDone, RunStatus::kFailed, RunStatus::kUnstable})
    if (text == ToString(status)) return status;
  return std::nullopt;
}

std::string LegacyReasonCode(RunStatus status) {
  return status == RunStatus::kDone ? "none" : status == RunStatus::kFailed ? "exception" : "unstable";
}

}  // namespace ss
