// One job run so that it survives being stopped: it starts from its newest good checkpoint, saves
// one at save points (every `checkpoint_seconds` of wall time, and whenever a stop is requested),
// and stops at the first save point after a stop request.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/run.h"

namespace ss {

struct ResumableRunDef {
  std::string checkpoint_path;      // <path> and <path>.prev are used
  double checkpoint_seconds = 600;  // wall time between checkpoints
  // Steps between the save points whose state is also kept in a file of its own,
  // keep_state_path(step); 0 = none. Independent of the checkpoints' wall-time rhythm.
  std::int64_t keep_state_steps = 0;
  std::function<std::string(std::int64_t step)> keep_state_path;
  std::function<void(const RunProgress&)> progress;  // first where it starts, then as it goes
  std::function<void(const std::string&)> log;       // checkpoint problems and resumptions
};

// The finished run, or nothing when it stopped at a save point on request (its state saved).
// `builds` becomes the commits that computed it (build_info.h, WithThisBuild).
std::optional<RunOutput> RunResumable(const JobDef& job, const ResumableRunDef& def, std::string* builds = nullptr);

// Removes a finished run's checkpoints.
void RemoveCheckpoints(const std::string& checkpoint_path);

}  // namespace ss
