// Runs one job from its first step to its last: stepping, recording, monitoring.
#pragma once

#include <functional>
#include <string>

#include "core/job.h"
#include "core/run_state.h"
#include "core/series.h"
#include "core/simulation.h"

namespace ss {

struct RunProgress {
  std::int64_t step, total_steps;
  double wall_seconds;
};

class RunLoop;

struct RunHooks {
  // Called about once per wall second with how far the run is.
  std::function<void(const RunProgress&)> progress;
  // Called at every save point, after the world was rebuilt; returning true stops the run there.
  std::function<bool(const RunLoop&)> save_point;
};

struct RunOutput {
  RunStatus status = RunStatus::kDone;
  std::string reason;
  std::string reason_code = "none";  // machine-readable: a monitor's (core/stability_monitor.h), "exception"
  Series series;
  Snapshots snapshots;
  std::int64_t steps_done = 0;
  double wall_seconds = 0.0;
};

// Resolves job.counts from phi when none are given (both zero).
JobDef ResolveCounts(JobDef job);

// The product's loop, resumable in pieces so a benchmark can interleave it with another.
class RunLoop {
 public:
  explicit RunLoop(const JobDef& job);
  // Goes on from a save point's state, exactly as the run that saved it would have.
  RunLoop(const JobDef& job, RunState state);

  // Steps until `until_step` (at most job.steps) or until a monitor trips. False once finished.
  bool Advance(std::int64_t until_step, const RunHooks& hooks = {});
  bool finished() const;

  const Simulation& simulation() const { return sim_; }
  const JobDef& job() const { return job_; }
  RunState State() const;
  const RunOutput& output() const { return out_; }
  RunOutput TakeOutput();

 private:
  void Record();
  void Check(const Sample& sample);
  void Snapshot();

  JobDef job_;
  Simulation sim_;
  RunOutput out_;
  double wall_seconds_ = 0.0;
};

// Never throws for physics trouble: an unstable run comes back with status kUnstable and why.
RunOutput RunJob(const JobDef& job, const RunHooks& hooks = {});

}  // namespace ss
