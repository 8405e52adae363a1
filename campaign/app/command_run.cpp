// stickslip run JOB.json -o RUN.h5 [--from STATE.h5]: one job, its analysis, one result file.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/app/progress_line.h"
#include "campaign/durable/atomic_file.h"
#include "campaign/format/build_info.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/format/run_file.h"
#include "campaign/spec/job_json.h"
#include "core/warm_start_state.h"

namespace ss {

namespace {

// The saved state `path` if `job` can go on from it: the same packing (phi, grains, seed) in the
// same cell at the same dt, before the job's end. Anything else may differ: that is what a
// continuation is for (a jam reached under one method or model, continued under another: the
// intruder's spin and hold, sleeping, bullets, a stopped grain's spin, the friction mixing).
// Otherwise nothing, and why.
std::optional<RunState> StateToGoOnFrom(const std::string& path, const JobDef& given, std::string* from,
                                        std::string* problem) {
  const JobDef job = ResolveCounts(given);
  JobDef saved_job;
  try {
    saved_job = ReadCheckpointJob(path);
  } catch (const std::exception& e) {
    *problem = e.what();
    return std::nullopt;
  }
  saved_job = ResolveCounts(saved_job);
  if (saved_job.phi != job.phi || saved_job.seed != job.seed || saved_job.counts.large != job.counts.large ||
      saved_job.counts.small != job.counts.small) {
    *problem = "the state is of another packing (phi, seed or grain counts differ)";
    return std::nullopt;
  }
  if (!SameCell(saved_job, job)) {
    *problem = "the state is of another cell (its rings or the intruder's orbit differ)";
    return std::nullopt;
  }
  if (saved_job.method.dt != job.method.dt) {
    *problem = "the state was saved at dt " + std::to_string(saved_job.method.dt) + ", the job runs at " +
               std::to_string(job.method.dt);
    return std::nullopt;
  }
  auto state = ReadCheckpoint(path, saved_job, problem);
  if (!state) return std::nullopt;
  if (state->world.step >= job.steps) {
    *problem = "the state is at step " + std::to_string(state->world.step) + ", not before the job's end";
    return std::nullopt;
  }
  if (!SameJoints(saved_job.method, job.method)) state->world.joint_impulses.clear();
  *from = "job " + JobId(saved_job) + " at step " + std::to_string(state->world.step);
  return state;
}

}  // namespace

int RunCommand(const std::string& job_path, const std::string& out_path, bool overwrite, const std::string& from_path) {
  // Everything is checked before any work starts, and nothing is written on a bad job.
  JobDef job;
  try {
    job = ReadJobFile(job_path);
  } catch (const JobError& e) {
    LogProblems("stickslip run: invalid job " + job_path + ":", e.problems());
    return 1;
  }
  if (FileExists(out_path) && !overwrite) {
    Log("stickslip run: " + out_path + " exists; pass --overwrite to replace it");
    return 1;
  }
  std::optional<RunState> state;
  std::string from, problem;
  if (!from_path.empty() && !(state = StateToGoOnFrom(from_path, job, &from, &problem))) {
    Log("stickslip run: cannot go on from " + from_path + ": " + problem);
    return 1;
  }
  const std::string id = JobId(job);
  std::ostringstream about;
  about << "job " << id << ": phi " << job.phi << " (" << job.counts.large << " large + " << job.counts.small
        << " small), mu_d_pb " << job.mu_d_pb << ", mu_s_pb " << job.mu_s_pb << ", seed " << job.seed << ", "
        << job.steps << " steps";
  Log(about.str());

  RunHooks hooks;
  const bool terminal = ::isatty(STDERR_FILENO);
  if (terminal)
    hooks.progress = [&](const RunProgress& p) {
      std::cerr << "\r" << ProgressLine(p, job.method.dt) << "   " << std::flush;
    };
  RunMeta meta{HostName(), 0, UtcNow(), "", from, state ? WithThisBuild(ReadCheckpointBuilds(from_path)) : GitCommit()};
  RunOutput out;
  if (state) {
    // Its own cost: the steps and wall time of the continuation, not of the run that saved it.
    Log("job " + id + ": going on from " + from);
    const std::int64_t from_step = state->world.step;
    state->wall_seconds = 0.0;
    RunLoop loop(job, std::move(*state));
    loop.Advance(job.steps, hooks);
    out = loop.TakeOutput();
    out.steps_done -= from_step;
  } else {
    out = RunJob(job, hooks);
  }
  meta.end_time = UtcNow();
  if (terminal) std::cerr << "\n";

  const RunStatistics stats = WriteRunFile(out_path, job, out, meta, AnalysisDef{});
  Log("job " + id + ": status " + ToString(out.status) + (out.reason.empty() ? "" : ": " + out.reason) + "; " +
      std::to_string(out.steps_done) + " steps in " + FormatDuration(out.wall_seconds) + " (" +
      std::to_string(static_cast<long>(out.steps_done / std::max(out.wall_seconds, 1e-9))) + " steps/s); " +
      std::to_string(stats.n_sticks) + " sticks");
  std::cout << out_path << "\n";
  return out.status == RunStatus::kDone ? 0 : 2;
}

}  // namespace ss
