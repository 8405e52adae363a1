#include "campaign/exec/execute_job.h"

#include "campaign/exec/resumable_run.h"
#include "campaign/spec/job_json.h"
#include "campaign/store/storage_error.h"

namespace ss {

std::optional<RunStatus> ExecuteJob(const JobDef& job, const ScheduleDef& def, const RunStore& store, int rank,
                                    const std::function<void(double)>& progress,
                                    const std::function<void(const std::string&)>& log) {
  const std::string id = JobId(job);
  RunMeta meta{HostName(), rank, UtcNow(), "", "", ""};  // builds: RunResumable's
  ResumableRunDef resumable;
  resumable.checkpoint_path = store.CheckpointPathOf(id);
  resumable.checkpoint_seconds = def.checkpoint_seconds;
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
