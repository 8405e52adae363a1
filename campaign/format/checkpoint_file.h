// A run's saved state on disk, beside its future run file: <id>.checkpoint.h5, the one before
// kept as <id>.checkpoint.h5.prev. Each is written under a temporary name, fsynced and renamed,
// so a checkpoint is whole or absent; a damaged one (unreadable, or its values changed: see
// state_digest.h) is reported and the older one (or the start) is used instead — never a crash,
// never wrong data.
#pragma once

#include <optional>
#include <string>

#include "campaign/h5/h5file.h"
#include "core/job.h"
#include "core/run_state.h"

namespace ss {

// Whether a file's root is a checkpoint's or a kept state's (both WriteCheckpoint's): it carries
// checkpoint_format, whatever its value, where run files and archives carry format_version and
// runs. The one test every reader of stored files uses to tell them apart.
bool IsCheckpoint(const h5::Group& root);

// `builds`: the commits that computed the state (build_info.h, WithThisBuild).
void WriteCheckpoint(const std::string& path, const JobDef& job, const RunState& state, const std::string& builds);

// The builds a checkpoint names; "unrecorded" for one written before checkpoints named them.
std::string ReadCheckpointBuilds(const std::string& path);

// The job a checkpoint belongs to (its stored canonical JSON); throws if unreadable.
JobDef ReadCheckpointJob(const std::string& path);

// How far a job had got at a checkpoint, for `stickslip status`: from the file's root attributes
// alone, not checked whole (the run that resumes from it checks it). Nothing if unreadable.
struct CheckpointProgress {
  std::int64_t step = 0, steps = 0;
  double age_seconds = 0.0;  // since the file was written
};
std::optional<CheckpointProgress> ReadCheckpointProgress(const std::string& path);

// The state in `path` if it is whole and belongs to `job`; otherwise nothing, and `problem`
// says why (empty when the file is simply absent).
std::optional<RunState> ReadCheckpoint(const std::string& path, const JobDef& job, std::string* problem);

}  // namespace ss
