#include "campaign/exec/resumable_run.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "campaign/exec/stop_request.h"
#include "campaign/format/build_info.h"
#include "campaign/format/checkpoint_file.h"

namespace ss {

namespace {

// The newest whole checkpoint of this job: the current one, else the one before it; `builds`
// becomes the builds that computed it.
std::optional<RunState> NewestCheckpoint(const JobDef& job, const ResumableRunDef& def, std::string* builds) {
  std::string problem;
  if (auto state = ReadCheckpoint(def.checkpoint_path, job, &problem)) {
    *builds = ReadCheckpointBuilds(def.checkpoint_path);
    return state;
  }
  if (!problem.empty() && def.log) def.log("checkpoint not used: " + problem);
  const bool current_rejected = !problem.empty();
  auto state = ReadCheckpoint(def.checkpoint_path + ".prev", job, &problem);
  if (!problem.empty() && def.log) def.log("checkpoint not used: " + problem);
  if (state) *builds = ReadCheckpointBuilds(def.checkpoint_path + ".prev");
  // The next save rotates the current file to .prev: a rejected one would replace the good one.
  if (state && current_rejected) std::remove(def.checkpoint_path.c_str());
  return state;
}

}  // namespace

std::optional<RunOutput> RunResumable(const JobDef& job, const ResumableRunDef& def, std::string* builds_out) {
  std::unique_ptr<RunLoop> loop;
  double wall_seconds = 0.0;  // of earlier sessions
  std::string builds;         // that computed the run
  if (auto state = NewestCheckpoint(job, def, &builds)) {
    const std::string earlier = builds;
    builds = WithThisBuild(earlier);
    if (def.log)
      def.log("resuming from the checkpoint at step " + std::to_string(state->world.step) +
              (builds == earlier ? "" : ", computed so far by build " + earlier + ", with build " + GitCommit()));
    wall_seconds = state->wall_seconds;
    loop = std::make_unique<RunLoop>(job, std::move(*state));
  } else {
    loop = std::make_unique<RunLoop>(job);
    builds = GitCommit();
  }
  // Where it starts, reported first: the campaign's time left goes by what is computed from here.
  if (def.progress) def.progress({loop->simulation().step(), job.steps, wall_seconds});
  using Clock = std::chrono::steady_clock;
  auto last_saved = Clock::now();
  RunHooks hooks;
  hooks.progress = def.progress;
  hooks.save_point = [&](const RunLoop& at) {
    const std::int64_t step = at.simulation().step();
    if (def.keep_state_steps > 0 && step % def.keep_state_steps == 0 && step < at.job().steps)
      WriteCheckpoint(def.keep_state_path(step), job, at.State(), builds);
    const bool stop = StopRequested();
    const double since = std::chrono::duration<double>(Clock::now() - last_saved).count();
    if (stop || since >= def.checkpoint_seconds) {
      WriteCheckpoint(def.checkpoint_path, job, at.State(), builds);
      last_saved = Clock::now();
    }
    return stop;
  };
  loop->Advance(loop->job().steps, hooks);
  if (!loop->finished()) return std::nullopt;
  if (builds_out) *builds_out = builds;
  return loop->TakeOutput();
}

void RemoveCheckpoints(const std::string& checkpoint_path) {
  std::remove(checkpoint_path.c_str());
  std::remove((checkpoint_path + ".prev").c_str());
}

}  // namespace ss
