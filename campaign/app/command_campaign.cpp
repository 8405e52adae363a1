// stickslip campaign SWEEP.json -o ARCHIVE.h5: the product's main job. Every rank runs this;
// rank 0 checks everything before any work, then masters, the others work.
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/app/progress_line.h"
#include "campaign/durable/atomic_file.h"
#include "campaign/durable/campaign_lock.h"
#include "campaign/durable/storage_error.h"
#include "campaign/exec/execute_job.h"
#include "campaign/exec/mpi_transport.h"
#include "campaign/exec/scheduler.h"
#include "campaign/exec/stop_request.h"
#include "campaign/spec/analysis_json.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/archive.h"
#include "campaign/store/run_reuse.h"

namespace ss {

namespace {

// The sweep the stored runs belong to (ARCHIVE.runs/sweep.json), its file named if damaged.
SweepDef StoredSweep(const RunStore& store, const std::string& text) {
  try {
    return ParseSweepText(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(store.directory() + "/sweep.json (the sweep of the stored runs) is damaged: " + e.what());
  }
}

// Why a sweep may not continue the stored campaign, or empty when it may: it may only add jobs.
std::string Incompatibility(const SweepDef& stored, const SweepDef& sweep, const std::vector<StoredRun>& runs) {
  std::set<std::string> ids;
  for (const JobDef& job : sweep.jobs) ids.insert(JobId(job));
  std::set<std::string> lost;
  for (const JobDef& job : stored.jobs)
    if (!ids.count(JobId(job))) lost.insert(JobId(job));
  for (const StoredRun& run : runs)
    if (!ids.count(run.job_id)) lost.insert(run.job_id);
  const bool analysis_changed = !SameAnalysis(stored.analysis, sweep.analysis);
  if (lost.empty() && !analysis_changed) return {};

  std::string why = "this sweep is not the stored campaign's, nor an extension of it:\n";
  why += SweepDifferences(stored.canonical_text, sweep.canonical_text);
  if (!lost.empty())
    why += "  " + std::to_string(lost.size()) + " stored job(s) would no longer belong to the campaign\n";
  if (analysis_changed) why += "  the analysis settings changed (use `stickslip analyze` to recompute)\n";
  why += "Use a new archive for a different campaign.";
  return why;
}

std::vector<std::string> JobIds(const SweepDef& sweep) {
  std::vector<std::string> ids;
  for (const JobDef& job : sweep.jobs) ids.push_back(JobId(job));
  return ids;
}

std::set<std::string> IdsOf(const std::vector<StoredRun>& runs) {
  std::set<std::string> ids;
  for (const StoredRun& run : runs) ids.insert(run.job_id);
  return ids;
}

// The sweep's jobs that the --reuse campaigns already did, their notes logged.
std::vector<ReusableRun> Reusable(const SweepDef& sweep, const std::vector<StoredRun>& stored,
                                  const std::vector<ReuseSource>& sources) {
  std::vector<std::string> notes;
  auto runs = FindReusableRuns(JobIds(sweep), IdsOf(stored), sources, sweep.analysis, notes);
  for (const std::string& note : notes) Log("--reuse: " + note);
  return runs;
}

void PrintDryRun(const SweepDef& sweep, const std::vector<StoredRun>& stored,
                 const std::vector<ReusableRun>& reusable) {
  std::set<std::string> done = IdsOf(stored), taken;
  for (const ReusableRun& run : reusable) taken.insert(run.job_id);
  std::printf("%-16s %7s %7s %7s %6s %11s %6s %11s  %s\n", "job_id", "phi", "mu_d_pb", "mu_s_pb", "seed", "steps",
              "grains", "est. time", "state");
  double total = 0.0;
  for (const JobDef& job : sweep.jobs) {
    const std::string id = JobId(job);
    const bool stored_run = done.count(id) > 0, reused = taken.count(id) > 0;
    if (!stored_run && !reused) total += EstimatedSeconds(job);
    std::printf("%-16s %7.4f %7.3f %7.3f %6llu %11lld %6d %11s  %s\n", id.c_str(), job.phi, job.mu_d_pb, job.mu_s_pb,
                static_cast<unsigned long long>(job.seed), static_cast<long long>(job.steps), job.counts.total(),
                FormatDuration(EstimatedSeconds(job)).c_str(),
                stored_run ? "stored"
                : reused   ? "reused"
                           : "to run");
  }
  std::printf("%zu jobs, %zu stored%s; about %s of one core to run the rest\n", sweep.jobs.size(), done.size(),
              reusable.empty() ? "" : (", " + std::to_string(reusable.size()) + " to reuse").c_str(),
              FormatDuration(total).c_str());
  // The estimate's constant was measured on another machine: the runs done here say how this
  // one compares (1.7 times slower for the paper's cell on the 2026-12-20 machine).
  std::map<std::string, double> measured;
  for (const StoredRun& run : stored)
    if (run.status == RunStatus::kDone) measured[run.job_id] = run.wall_seconds;
  if (const double ratio = MeasuredOverEstimated(sweep.jobs, measured); ratio > 0.0)
    std::printf("the %zu done runs stored here took %.2f times their estimate: at that speed, about %s\n",
                measured.size(), ratio, FormatDuration(ratio * total).c_str());
}

// The campaign's JobRunner: the real run, its file stored, its lines in this rank's log.
JobRunner StoringRunner(const RunStore& store) {
  return [&store](const JobDef& job, const ScheduleDef& def, int rank, const std::function<void(double)>& progress) {
    const std::string id = JobId(job);
    return ExecuteJob(job, def, store, rank, progress,
                      [&](const std::string& line) { Log("job " + id + ": " + line); });
  };
}

// Said after every storage fault: what is safe and what to do.
const char* const kAfterStorageFault =
    "stickslip campaign: stopped; every stored run is intact; once the file system takes writes again (space "
    "freed, made writable), run the same command to resume";

// Ends the campaign on every rank at once: a rank, or the master itself, could not store a file.
// The running jobs lose what they did since their last checkpoint; nothing stored is touched.
[[noreturn]] void StopOnStorageFault(MpiTransport& transport, const std::string& what) {
  Log("stickslip campaign: " + what);
  Log(kAfterStorageFault);
  transport.Abort(kStorageFaultExitCode);
}

int Master(const CampaignOptions& o, MpiTransport& transport, bool& scheduled) {
  const std::string& sweep_path = o.sweep_path;
  const std::string& archive_path = o.archive_path;
  SweepDef sweep;
  try {
    sweep = ReadSweepFile(sweep_path);
  } catch (const SweepError& e) {
    LogProblems("stickslip campaign: invalid sweep " + sweep_path + ":", e.problems());
    return 1;
  }
  RunStore store(archive_path + ".runs");
  const std::vector<ReuseSource> sources = ReuseSources(o.reuse);
  if (o.dry_run) {
    const auto stored = store.StoredRuns();
    PrintDryRun(sweep, stored, Reusable(sweep, stored, sources));
    return 0;
  }
  if (IsSlimCopy(archive_path)) {
    Log("stickslip campaign: " + archive_path +
        " is a slim copy (stickslip slim: no time series), not an archive a "
        "campaign can resume; refusing to replace it. Run the campaign into another file");
    return 1;
  }
  // A read-only folder is refused here, before the lock file or anything else is written.
  RequireWritableFolder(DirectoryOf(archive_path));
  if (FileExists(store.directory())) RequireWritableFolder(store.directory());
  CampaignLock lock(archive_path + ".lock");
  if (!lock.warning().empty()) Log(lock.warning());
  store.RemoveLeftovers();
  RemoveTemporariesOf(archive_path);
  std::vector<StoredRun> runs = store.StoredRuns();  // the one scan of the run files
  const bool folder_empty = !store.ReadSweepText() && runs.empty();
  if (FileExists(archive_path) && IsCampaignArchive(archive_path)) {
    // Runs only the archive holds (it was copied without its run folder, or with part of it) go
    // back into the folder: the archive is rebuilt from the folder below, and would lose them.
    if (const std::size_t n = ImportArchive(archive_path, store, IdsOf(runs))) {
      Log("recovered " + std::to_string(n) + " runs from " + archive_path + " into " + store.directory());
      runs = store.StoredRuns();
    }
  } else if (folder_empty && FileExists(archive_path)) {
    Log("stickslip campaign: " + archive_path +
        " exists and is not a stickslip campaign archive; refusing to replace it");
    return 1;
  }
  if (const auto stored_text = store.ReadSweepText()) {
    const std::string why = Incompatibility(StoredSweep(store, *stored_text), sweep, runs);
    if (!why.empty()) {
      Log("stickslip campaign: " + why);
      return 1;
    }
  } else if (!runs.empty()) {
    Log("stickslip campaign: " + store.directory() + " holds runs but no sweep.json; refusing to guess");
    return 1;
  }

  store.CreateDirectory();
  store.WriteSweepText(sweep.canonical_text);
  if (o.retry_failed) {
    for (const StoredRun& run : runs)
      if (run.status != RunStatus::kDone) store.SetAside(run.job_id);
    runs.erase(
        std::remove_if(runs.begin(), runs.end(), [](const StoredRun& r) { return r.status != RunStatus::kDone; }),
        runs.end());
  }
  if (!sources.empty()) {
    const auto reusable = Reusable(sweep, runs, sources);
    for (const ReusableRun& run : reusable) {
      CopyRunInto(store, run);
      runs.push_back({run.job_id, RunStatus::kDone});
    }
    std::sort(runs.begin(), runs.end(), [](const StoredRun& a, const StoredRun& b) { return a.job_id < b.job_id; });
    Log("--reuse: " + std::to_string(reusable.size()) + " run(s) copied in from other campaigns instead of run again");
  }
  Archive archive(archive_path, store, sweep);
  Log(archive.Synchronize(runs));

  const std::set<std::string> stored = IdsOf(runs);
  std::vector<JobDef> pending;
  for (const JobDef& job : sweep.jobs)
    if (!stored.count(JobId(job))) pending.push_back(job);
  std::set<std::string> checkpointed;  // run first (RunMaster)
  for (const JobDef& job : pending)
    if (FileExists(store.CheckpointPathOf(JobId(job)))) checkpointed.insert(JobId(job));
  Log("campaign " + sweep.name + ": " + std::to_string(sweep.jobs.size()) + " jobs, " + std::to_string(stored.size()) +
      " stored, " + std::to_string(pending.size()) + " to run on " + std::to_string(transport.size()) + " rank(s), " +
      std::to_string(checkpointed.size()) + " from a checkpoint first");

  std::size_t failed = 0;
  SchedulerEvents events;
  events.stored = [&](const std::string& id, RunStatus status) {
    try {
      if (!archive.Add({id, status}) && archive.waiting() == 1)
        Log("the archive is held open by another program (a reader): stored runs wait in " + store.directory() +
            " and go in once it is free");
    } catch (const std::exception& e) {
      StopOnStorageFault(transport, e.what());
    }
    if (status == RunStatus::kDone) return;
    ++failed;
    Log("job " + id + " " + ToString(status) + " (see status)");
  };
  events.progress = [](const CampaignProgress& p) { Log(CampaignProgressLine(p)); };
  events.fault = [&](int rank, const std::string& id, const std::string& why) {
    StopOnStorageFault(transport, "rank " + std::to_string(rank) + ", job " + id + ": " + why);
  };
  scheduled = true;  // from here on the scheduler tells the workers when to stop
  const std::size_t unfinished =
      RunMaster(transport, pending, {sweep.analysis, o.checkpoint_seconds, o.keep_states_every}, StoringRunner(store),
                events, checkpointed);
  if (const std::string note = archive.Complete(); !note.empty()) Log(note);
  if (unfinished > 0) {
    Log("campaign " + sweep.name + " stopped on request: " + std::to_string(unfinished) +
        " job(s) unfinished, running ones saved at checkpoints; run the same command to resume");
    return kInterruptedExitCode;
  }
  Log("campaign " + sweep.name + " complete: " + std::to_string(sweep.jobs.size()) + " jobs in " + archive_path +
      (failed ? ", " + std::to_string(failed) + " of this session's runs failed or unstable" : ""));
  return 0;
}

}  // namespace

int CampaignCommand(const CampaignOptions& options) {
  InstallStopHandlers();
  MpiTransport transport;
  SetLogRank(transport.rank());
  const RunStore store(options.archive_path + ".runs");
  if (transport.rank() != 0) {
    RunWorker(transport, StoringRunner(store));
    return 0;
  }
  int rc = 0;
  bool scheduled = false;
  try {
    rc = Master(options, transport, scheduled);
  } catch (const StorageError& e) {
    Log(std::string("stickslip campaign: ") + e.what());
    Log(kAfterStorageFault);
    rc = kStorageFaultExitCode;
  } catch (const std::exception& e) {
    Log(std::string("stickslip campaign: ") + e.what());
    rc = 1;
  }
  if (!scheduled)
    StopWorkers(transport);  // after a refusal, the workers' only word
  else if (rc != 0 && rc != kInterruptedExitCode)
    transport.Abort(rc);
  return rc;
}

}  // namespace ss
