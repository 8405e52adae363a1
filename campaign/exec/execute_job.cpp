#include "campaign/exec/execute_job.h"

#include <algorithm>
#include <cmath>

#include "campaign/durable/storage_error.h"
#include "campaign/exec/resumable_run.h"
#include "campaign/spec/job_json.h"

namespace ss {

std::optional<RunStatus> ExecuteJob(const JobDef& job, const ScheduleDef& def, const RunStore& store, int rank,
                                    const std::function<void(double)>& progress,
                                    const std::function<void(const std::string&)>& log) {
  const std::string id = JobId(job);
  RunMeta meta{HostName(), rank, UtcNow(), "", "", ""};  // builds: RunResumable's
  ResumableRunDef resumable;
  resumable.checkpoint_path = store.CheckpointPathOf(id);
  resumable.checkpoint_seconds = def.checkpoint_seconds;
  if (def.keep_states_every > 0.0) {
    // Whole save points only: a kept state is one the run passes through whether or not it stops.
    const std::int64_t every = std::max<std::int64_t>(1, std::llround(def.keep_states_every / job.method.dt));
    const std::int64_t save = std::max<std::int64_t>(1, job.method.save_interval);
    resumable.keep_state_steps = (every + save - 1) / save * save;
    resumable.keep_state_path = [&store, id](std::int64_t step) { return store.StatePathOf(id, step); };
  }
  resumable.progress = [&](const RunProgress& p) { progress(double(p.step) / p.total_steps); };
  resumable.log = log;
  RunOutput out;
  try {
    std::optional<RunOutput> finished = RunResumable(job, resumable, &meta.builds);
    if (!finished) return std::nullopt;
    out = std::move(*finished);
  } catch (const StorageError&) {
    throw;  // a checkpoint could not be written: the job did not fail, the disk did
  } catch (const std::exception& e) {
    out = RunOutput{};
    out.status = RunStatus::kFailed;
    out.reason = e.what();
    out.reason_code = "exception";
  }
  meta.end_time = UtcNow();
  store.Write(job, out, meta, def.analysis);
  RemoveCheckpoints(resumable.checkpoint_path);
  return out.status;
}

}  // namespace ss
