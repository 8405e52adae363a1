#include "core/series.h"

namespace ss {

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kDone: return "done";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kUnstable: return "unstable";
  }
  return "unknown";
}

}  // namespace ss
