// The MPI master and its workers. Rank 0 hands out jobs, longest first, and alone writes the
// archive; it also runs jobs itself on a second thread, because a master that only waited would
// leave one of N cores idle. Waiting is MPI_Iprobe and a short sleep, never a busy MPI_Recv.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "campaign/store/run_store.h"
#include "core/job.h"

namespace ss {

struct SchedulerEvents {
  // A job's run file is stored (status "done", "failed" or "unstable").
  std::function<void(const std::string& job_id, const std::string& status)> stored;
};

struct ScheduleDef {
  AnalysisDef analysis;
  double checkpoint_seconds = 600;  // wall time between a running job's checkpoints
};

// Rank 0: runs `pending` over every rank (itself included) and returns when all are stored, or,
// after a stop request, once every running job has saved its checkpoint. Returns the number of
// jobs left unfinished.
std::size_t RunMaster(const std::vector<JobDef>& pending, const RunStore& store, const ScheduleDef& def,
                      const SchedulerEvents& events);
// Ranks > 0: run what the master sends until it says stop.
void RunWorker(const RunStore& store);
// Rank 0 on a refusal before any work: tells every worker to exit.
void StopWorkers();

// Runs one job (from its checkpoint if it has one) and stores its file; an exception becomes a
// stored run with status "failed". Returns the status, or "interrupted" after a stop request.
std::string ExecuteJob(const JobDef& job, const ScheduleDef& def, const RunStore& store, int rank,
                       const std::function<void(double fraction)>& progress);

}  // namespace ss
