// stickslip run JOB.json -o RUN.h5: one job, its analysis, one result file.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "campaign/store/atomic_file.h"
#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/spec/job_json.h"
#include "campaign/app/progress_line.h"
#include "campaign/store/run_file.h"

namespace ss {

int RunCommand(const std::string& job_path, const std::string& out_path, bool overwrite) {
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
  const std::string id = JobId(job);
  std::ostringstream about;
  about << "job " << id << ": phi " << job.phi << " (" << job.counts.large << " large + " << job.counts.small
        << " small), mu_d_pb " << job.mu_d_pb << ", mu_s_pb " << job.mu_s_pb << ", seed " << job.seed << ", "
        << job.steps << " steps";
  Log(about.str());

  RunHooks hooks;
  const bool terminal = ::isatty(STDERR_FILENO);
  if (terminal)
    hooks.progress = [&](const RunProgress& p) { std::cerr << "\r" << ProgressLine(p, job.method.dt) << "   " << std::flush; };
  RunMeta meta{HostName(), 0, UtcNow(), ""};
  RunOutput out = RunJob(job, hooks);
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
