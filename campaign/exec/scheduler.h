// The master and its workers. Rank 0 hands out jobs, longest first; it also runs jobs itself on
// a second thread (LocalWorker), because a master that only waited would leave one of N cores
// idle. Waiting is a poll and a short sleep, never a blocking receive. The ranks talk through a
// Transport (MPI in a campaign, in-process mailboxes in tests), and a JobRunner runs each job
// (ExecuteJob in a campaign, a stand-in in tests), so this file is the scheduling logic alone.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "campaign/exec/transport.h"
#include "core/job.h"
#include "core/series.h"

namespace ss {

// The settings every job of a campaign runs with; the master sends them with each job.
struct ScheduleDef {
  AnalysisDef analysis;
  double checkpoint_seconds = 600;  // wall time between a running job's checkpoints
  // Time units between the save points whose state each job also keeps as a file of its own
  // (RunStore::StatePathOf), to continue from later (`run --from`); 0 = none.
  double keep_states_every = 0.0;
};

// Runs one job on `rank` and stores its result; returns its status, or nothing when it stopped
// at a save point on request. `progress` takes the fraction done.
using JobRunner = std::function<std::optional<RunStatus>(const JobDef& job, const ScheduleDef& def, int rank,
                                                         const std::function<void(double)>& progress)>;

// What the master knows of the campaign, for its progress line.
struct CampaignProgress {
  std::size_t done = 0, failed = 0, pending = 0;  // failed counts failed and unstable runs
  std::map<std::string, double> running;          // job id -> fraction done
  double elapsed_seconds = 0.0;
  double fraction_done = 0.0;  // by estimated cost (EstimatedCost), running jobs' part included
  // The part of fraction_done computed since this start: a job resumed from a checkpoint brings
  // its earlier sessions' part, which the time left must not count as this session's speed.
  double fraction_this_session = 0.0;
  // The running job furthest from its end at its own speed since its first report (NaN before
  // any has moved). The campaign cannot end sooner, though the share above says so once fewer
  // jobs than ranks are left: one long job beside idle ranks.
  double slowest_job_seconds_left = NAN;
};

struct SchedulerEvents {
  // A job's run file is stored.
  std::function<void(const std::string& job_id, RunStatus status)> stored;
  // Every 10 s, after a job is stored and when a stop request arrives.
  std::function<void(const CampaignProgress&)> progress;
  // A rank could not store its job (a StorageError: a full disk): the campaign cannot go on.
  // A campaign's handler ends every rank at once; if it returns, RunMaster throws.
  std::function<void(int rank, const std::string& job_id, const std::string& why)> fault;
};

// Rank 0: runs `pending` over every rank (itself included) and returns when all are stored, or,
// after a stop request, once every running job has saved its checkpoint. Returns the number of
// jobs left unfinished. The jobs of `first` (those with a checkpoint) go out before the others,
// each group longest first.
std::size_t RunMaster(Transport& transport, const std::vector<JobDef>& pending, const ScheduleDef& def,
                      const JobRunner& run, const SchedulerEvents& events, const std::set<std::string>& first = {});
// Ranks > 0: run what the master sends until it says stop, or until a job cannot be stored
// (the master is told and ends the campaign).
void RunWorker(Transport& transport, const JobRunner& run);
// Rank 0 on a refusal before any work: tells every worker to exit.
void StopWorkers(Transport& transport);

}  // namespace ss
