// The master loop's logic, without mpirun: ranks are threads talking through InProcessNetwork,
// and the jobs are stand-ins that return a status at once (or when the test says so).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "campaign/exec/in_process_transport.h"
#include "campaign/exec/scheduler.h"
#include "campaign/exec/stop_request.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/sweep.h"
#include "test_scenes.h"

namespace ss {
namespace {

// Jobs of different lengths, so that "longest first" has an order to follow.
std::vector<JobDef> Jobs(int n) {
  std::vector<JobDef> jobs;
  for (int i = 0; i < n; ++i) jobs.push_back(test::SmallJob(0.75, 1 + i, 1000 + 500 * ((i * 3) % n)));
  return jobs;
}

// What the stand-in runner saw, from every rank's thread.
struct Record {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::pair<std::string, int>> started;  // job id, rank, in start order
  std::vector<ScheduleDef> defs;

  void Start(const JobDef& job, const ScheduleDef& def, int rank) {
    std::lock_guard<std::mutex> lock(mutex);
    started.emplace_back(JobId(job), rank);
    defs.push_back(def);
    changed.notify_all();
  }
  // Waits (at most 30 s) until some job has started on `rank`.
  bool WaitForRank(int rank) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(30), [&] {
      return std::any_of(started.begin(), started.end(), [&](const auto& s) { return s.second == rank; });
    });
  }
};

// Runs RunMaster on rank 0 and RunWorker on the others until the master returns.
struct Campaign {
  explicit Campaign(int ranks) : network(ranks) {}

  std::size_t Run(const std::vector<JobDef>& jobs, const ScheduleDef& def, const JobRunner& run,
                  const std::set<std::string>& first = {}) {
    std::vector<std::thread> workers;
    for (int r = 1; r < network.rank(0).size(); ++r) workers.emplace_back([&, r] { RunWorker(network.rank(r), run); });
    SchedulerEvents events;
    events.stored = [&](const std::string& id, RunStatus status) { stored.emplace_back(id, status); };
    events.progress = [&](const CampaignProgress& p) { reports.push_back(last_progress = p); };
    events.fault = [&](int rank, const std::string& id, const std::string& why) { faults.push_back({rank, id, why}); };
    std::size_t unfinished = 0;
    try {
      unfinished = RunMaster(network.rank(0), jobs, def, run, events, first);
    } catch (const std::runtime_error& e) {
      thrown = e.what();
      // What MPI_Abort does in a campaign: every worker stops, whatever it was waiting for.
      for (int r = 1; r < network.rank(0).size(); ++r) network.rank(0).Send(r, Tag::kStop, "");
    }
    for (std::thread& t : workers) t.join();
    return unfinished;
  }

  struct Fault {
    int rank;
    std::string job_id, why;
  };
  InProcessNetwork network;
  std::vector<std::pair<std::string, RunStatus>> stored;
  std::vector<Fault> faults;
  std::string thrown;  // what RunMaster threw, if it did
  CampaignProgress last_progress;
  std::vector<CampaignProgress> reports;  // every progress report, in order
};

TEST(SchedulerTest, OneRankRunsEveryJobOnceLongestFirst) {
  const std::vector<JobDef> jobs = Jobs(6);
  Record record;
  Campaign campaign(1);
  const auto unfinished = campaign.Run(jobs, {}, [&](const JobDef& job, const ScheduleDef& def, int rank, auto&) {
    record.Start(job, def, rank);
    return std::optional<RunStatus>(RunStatus::kDone);
  });
  EXPECT_EQ(unfinished, 0u);
  ASSERT_EQ(record.started.size(), jobs.size());
  for (std::size_t i = 1; i < record.started.size(); ++i) {
    auto cost = [&](const std::string& id) {
      for (const JobDef& j : jobs)
        if (JobId(j) == id) return EstimatedCost(j);
      return -1.0;
    };
    EXPECT_GE(cost(record.started[i - 1].first), cost(record.started[i].first)) << "job " << i;
  }
  std::map<std::string, int> times;
  for (const auto& [id, status] : campaign.stored) ++times[id];
  for (const JobDef& job : jobs) EXPECT_EQ(times[JobId(job)], 1) << JobId(job);
  EXPECT_EQ(campaign.last_progress.done, jobs.size());
  EXPECT_EQ(campaign.last_progress.pending, 0u);
}

// Saved work goes first, however short: resumed on fewer ranks, a campaign would otherwise leave
// it waiting to its end.
TEST(SchedulerTest, JobsWithACheckpointRunBeforeTheOthersEachGroupLongestFirst) {
  const std::vector<JobDef> jobs = Jobs(5);
  std::vector<JobDef> by_cost = jobs;
  std::sort(by_cost.begin(), by_cost.end(),
            [](const JobDef& a, const JobDef& b) { return EstimatedCost(a) < EstimatedCost(b); });
  ASSERT_LT(EstimatedCost(by_cost[1]), EstimatedCost(by_cost[2]));
  const std::set<std::string> first = {JobId(by_cost[0]), JobId(by_cost[1])};  // the two shortest
  Record record;
  Campaign campaign(1);
  campaign.Run(
      jobs, {},
      [&](const JobDef& job, const ScheduleDef& def, int rank, auto&) {
        record.Start(job, def, rank);
        return std::optional<RunStatus>(RunStatus::kDone);
      },
      first);
  ASSERT_EQ(record.started.size(), jobs.size());
  EXPECT_EQ(record.started[0].first, JobId(by_cost[1]));
  EXPECT_EQ(record.started[1].first, JobId(by_cost[0]));
  EXPECT_EQ(record.started[2].first, JobId(by_cost[4]));
}

// A job reports first where it starts (RunResumable): a resumed one, its checkpoint's fraction.
// The campaign's share done counts that part, its share done in this session (the speed its
// time left goes by) does not. On a worker rank and on rank 0's own thread alike.
TEST(SchedulerTest, WhatAResumedJobBroughtIsNotThisSessionsWork) {
  const std::vector<JobDef> jobs = Jobs(4);
  std::map<std::string, double> starts_at;  // two resumed, two fresh
  double cost = 0.0, here = 0.0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    starts_at[JobId(jobs[i])] = i % 2 ? 0.0 : 0.6;
    cost += EstimatedCost(jobs[i]);
    here += (1.0 - starts_at[JobId(jobs[i])]) * EstimatedCost(jobs[i]);
  }
  Campaign campaign(2);
  campaign.Run(jobs, {}, [&](const JobDef& job, const ScheduleDef&, int, auto& progress) {
    progress(starts_at.at(JobId(job)));
    progress(0.9);
    return std::optional<RunStatus>(RunStatus::kDone);
  });
  ASSERT_EQ(campaign.stored.size(), jobs.size());
  EXPECT_DOUBLE_EQ(campaign.last_progress.fraction_done, 1.0);
  EXPECT_NEAR(campaign.last_progress.fraction_this_session, here / cost, 1e-12);
}

// Once the short job is stored, the long one runs alone: the campaign's time left is the long
// job's own, at its speed since its first report (half done in >= 0.3 s: >= 0.3 s left).
TEST(SchedulerTest, AReportGivesTheSlowestRunningJobsTimeLeftAtItsOwnSpeed) {
  std::mutex mutex;
  std::condition_variable changed;
  bool long_half_done = false, short_stored = false;
  Campaign campaign(2);
  campaign.Run(Jobs(2), {}, [&](const JobDef&, const ScheduleDef&, int rank, auto& progress) {
    std::unique_lock<std::mutex> lock(mutex);
    if (rank == 0) {  // the long job, on rank 0's own thread: its reports are not thinned out
      progress(0.0);
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      progress(0.5);
      lock.lock();
      long_half_done = true;
      changed.notify_all();
      changed.wait_for(lock, std::chrono::seconds(30), [&] { return short_stored; });
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the master reports the store
    } else {
      changed.wait_for(lock, std::chrono::seconds(30), [&] { return long_half_done; });
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the master takes in the 50%
      lock.lock();
      short_stored = true;  // stored as soon as this returns
      changed.notify_all();
    }
    return std::optional<RunStatus>(RunStatus::kDone);
  });
  ASSERT_EQ(campaign.stored.size(), 2u);
  const auto alone = std::find_if(campaign.reports.begin(), campaign.reports.end(),
                                  [](const CampaignProgress& p) { return p.done == 1 && p.running.size() == 1; });
  ASSERT_NE(alone, campaign.reports.end());
  EXPECT_DOUBLE_EQ(alone->running.begin()->second, 0.5);
  EXPECT_GE(alone->slowest_job_seconds_left, 0.3);
  EXPECT_LT(alone->slowest_job_seconds_left, 30.0);
  EXPECT_TRUE(std::isnan(campaign.reports.front().slowest_job_seconds_left));  // nothing moved yet
}

TEST(SchedulerTest, WorkersRunJobsWithTheMastersSettings) {
  const std::vector<JobDef> jobs = Jobs(8);
  ScheduleDef def;
  def.analysis.force_bins = 17;
  def.analysis.skip_revolutions = 0.25;
  def.checkpoint_seconds = 42;
  Record record;
  Campaign campaign(3);
  const auto unfinished = campaign.Run(jobs, def, [&](const JobDef& job, const ScheduleDef& d, int rank, auto&) {
    record.Start(job, d, rank);
    // Rank 0 holds its first job until the workers have one each: every rank works.
    if (rank == 0) {
      EXPECT_TRUE(record.WaitForRank(1) && record.WaitForRank(2));
    }
    return std::optional<RunStatus>(RunStatus::kDone);
  });
  EXPECT_EQ(unfinished, 0u);
  EXPECT_EQ(campaign.stored.size(), jobs.size());
  std::map<std::string, int> rank_of;
  for (const auto& [id, rank] : record.started) EXPECT_TRUE(rank_of.emplace(id, rank).second) << id << " ran twice";
  EXPECT_EQ(rank_of.size(), jobs.size());
  for (const ScheduleDef& d : record.defs) {
    EXPECT_EQ(d.analysis.force_bins, 17);
    EXPECT_EQ(d.analysis.skip_revolutions, 0.25);
    EXPECT_EQ(d.checkpoint_seconds, 42);
  }
}

TEST(SchedulerTest, FailedAndUnstableRunsAreReportedWithTheirStatus) {
  const std::vector<JobDef> jobs = Jobs(6);
  std::map<std::string, RunStatus> planned;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    planned[JobId(jobs[i])] = i % 3 == 0 ? RunStatus::kDone : i % 3 == 1 ? RunStatus::kFailed : RunStatus::kUnstable;
  Campaign campaign(2);
  campaign.Run(jobs, {}, [&](const JobDef& job, const ScheduleDef&, int, auto&) {
    return std::optional<RunStatus>(planned.at(JobId(job)));
  });
  ASSERT_EQ(campaign.stored.size(), jobs.size());
  for (const auto& [id, status] : campaign.stored) EXPECT_EQ(status, planned.at(id)) << id;
  EXPECT_EQ(campaign.last_progress.done, 2u);
  EXPECT_EQ(campaign.last_progress.failed, 4u);
}

TEST(SchedulerTest, AfterAStopRequestNothingMoreIsHandedOut) {
  const std::vector<JobDef> jobs = Jobs(5);
  Record record;
  Campaign campaign(2);
  const auto unfinished = campaign.Run(jobs, {}, [&](const JobDef& job, const ScheduleDef& d, int rank, auto&) {
    record.Start(job, d, rank);
    RequestStop();  // as a signal would; the job saves its state and reports "interrupted"
    return std::optional<RunStatus>();
  });
  ClearStopRequests();
  // At most the two jobs running when the stop came (one per rank) were started at all.
  EXPECT_LE(record.started.size(), 2u);
  EXPECT_TRUE(campaign.stored.empty());
  EXPECT_EQ(unfinished, jobs.size());
}

// The bug: a full disk while a job's run file was written ended the process in std::terminate
// (exit 134), from rank 0's worker thread. A job that cannot be stored now reaches the master
// as a fault naming its rank and job; it is not reported stored, not even as failed.
TEST(SchedulerTest, AJobThatCannotBeStoredIsAFaultNamingItsRank) {
  for (int faulty_rank : {0, 1}) {
    SCOPED_TRACE(faulty_rank);
    const std::vector<JobDef> jobs = Jobs(4);
    std::string faulty_job;
    std::mutex mutex;
    Campaign campaign(2);
    campaign.Run(jobs, {}, [&](const JobDef& job, const ScheduleDef&, int rank, auto&) {
      std::lock_guard<std::mutex> lock(mutex);
      if (rank == faulty_rank && faulty_job.empty()) {
        faulty_job = JobId(job);
        throw std::runtime_error("cannot write x.h5: no space left on device");
      }
      return std::optional<RunStatus>(RunStatus::kDone);
    });
    ASSERT_EQ(campaign.faults.size(), 1u);
    EXPECT_EQ(campaign.faults[0].rank, faulty_rank);
    EXPECT_EQ(campaign.faults[0].job_id, faulty_job);
    EXPECT_EQ(campaign.faults[0].why, "cannot write x.h5: no space left on device");
    EXPECT_NE(campaign.thrown.find("job " + faulty_job), std::string::npos) << campaign.thrown;
    for (const auto& [id, status] : campaign.stored) EXPECT_NE(id, faulty_job);
  }
}

TEST(SchedulerTest, MoreRanksThanJobsAndStopWorkersLetEveryWorkerExit) {
  Record record;
  auto run = [&](const JobDef& job, const ScheduleDef& d, int rank, auto&) {
    record.Start(job, d, rank);
    return std::optional<RunStatus>(RunStatus::kDone);
  };
  Campaign campaign(4);
  EXPECT_EQ(campaign.Run(Jobs(1), {}, run), 0u);  // Run joins every worker's thread
  EXPECT_EQ(record.started.size(), 1u);

  // A refusal before any work: the workers ask for a job and are told to stop.
  InProcessNetwork network(3);
  std::vector<std::thread> workers;
  for (int r = 1; r < 3; ++r) workers.emplace_back([&, r] { RunWorker(network.rank(r), run); });
  StopWorkers(network.rank(0));
  for (std::thread& t : workers) t.join();
  EXPECT_EQ(record.started.size(), 1u);
}

}  // namespace
}  // namespace ss
