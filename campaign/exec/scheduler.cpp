#include "campaign/exec/scheduler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <thread>

#include "campaign/exec/local_worker.h"
#include "campaign/exec/stop_request.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/job_message.h"
#include "campaign/spec/run_outcome.h"
#include "campaign/spec/sweep.h"

namespace ss {

namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(20);
constexpr auto kProgressInterval = std::chrono::seconds(10);

using Clock = std::chrono::steady_clock;

// "<job id> <rest>" -> both parts.
std::pair<std::string, std::string> SplitId(const std::string& text) {
  const auto space = text.find(' ');
  return {text.substr(0, space), space == std::string::npos ? "" : text.substr(space + 1)};
}

}  // namespace

std::size_t RunMaster(Transport& transport, const std::vector<JobDef>& pending_in, const ScheduleDef& def,
                      const JobRunner& run, const SchedulerEvents& events, const std::set<std::string>& first) {
  std::vector<JobDef> pending = pending_in;
  // Longest first, so the campaign does not end waiting on one long job; but saved work first:
  // resumed on fewer ranks than it stopped with, a campaign would leave it waiting to its end.
  std::stable_sort(pending.begin(), pending.end(), [&](const JobDef& a, const JobDef& b) {
    const bool a_first = first.count(JobId(a)) > 0, b_first = first.count(JobId(b)) > 0;
    return a_first != b_first ? a_first : EstimatedCost(a) > EstimatedCost(b);
  });
  std::deque<JobDef> queue(pending.begin(), pending.end());
  std::map<std::string, double> cost_of;
  double cost_total = 0.0, cost_done = 0.0, cost_done_here = 0.0;  // here: in this session
  struct FirstReport {
    double fraction;  // where the job starts: a resumed one, at its checkpoint
    Clock::time_point at;
  };
  std::map<std::string, FirstReport> first_report;  // of each running job
  for (const JobDef& job : queue) cost_total += cost_of[JobId(job)] = EstimatedCost(job);
  CampaignProgress board;
  board.pending = queue.size();
  std::size_t interrupted = 0;
  const Clock::time_point start = Clock::now();

  int stopped_workers = 0;
  LocalWorker local(run, def);
  bool stopping = false;
  auto last_report = Clock::now() - std::chrono::hours(1);

  auto handle = [&](const Message& m) {
    const auto [id, rest] = SplitId(m.text);
    if (m.tag == Tag::kProgress) {
      board.running[id] = std::stod(rest);
      first_report.emplace(id, FirstReport{board.running[id], Clock::now()});
      return;
    }
    if (m.tag == Tag::kFault) {
      if (events.fault) events.fault(m.source, id, rest);
      throw std::runtime_error("rank " + std::to_string(m.source) + ", job " + id + ": " + rest);
    }
    if (m.tag != Tag::kStored) return;
    board.running.erase(id);
    const double resumed = first_report.count(id) ? first_report.at(id).fraction : 0.0;
    first_report.erase(id);
    const std::optional<RunStatus> status = ParseRunStatus(rest);
    if (!status) {  // "interrupted": stopped at a save point, its state saved
      ++interrupted;
      return;
    }
    ++(*status == RunStatus::kDone ? board.done : board.failed);
    cost_done += cost_of[id];
    cost_done_here += (1.0 - resumed) * cost_of[id];
    if (events.stored) events.stored(id, *status);
    last_report = {};
  };

  auto take_next = [&] {
    const JobDef job = queue.front();
    queue.pop_front();
    --board.pending;
    board.running[JobId(job)] = 0.0;
    return job;
  };

  while (!queue.empty() || !board.running.empty() || stopped_workers < transport.size() - 1) {
    bool busy = false;
    if (StopRequested() && !stopping) {
      // Hand out nothing more; running jobs stop at their next save point and report back.
      stopping = true;
      queue.clear();
      last_report = {};
    }
    for (const Message& m : local.TakeEvents()) handle(m), busy = true;
    if (!queue.empty() && local.idle()) {
      local.Give(take_next());  // rank 0's own thread takes a job too
      busy = true;
    }
    while (auto m = transport.Poll()) {
      busy = true;
      if (m->tag == Tag::kReady) {
        if (queue.empty()) {
          transport.Send(m->source, Tag::kStop, "");
          ++stopped_workers;
        } else {
          const JobMessage message{take_next(), def.analysis, def.checkpoint_seconds, def.keep_states_every};
          transport.Send(m->source, Tag::kJob, JobMessageText(message));
        }
      } else {
        handle(*m);
      }
    }
    const auto now = Clock::now();
    if (now - last_report > kProgressInterval) {
      double in_flight = 0.0, in_flight_here = 0.0;  // estimated cost already spent on running jobs
      board.slowest_job_seconds_left = NAN;
      for (const auto& [id, f] : board.running) {
        in_flight += f * cost_of.at(id);
        if (!first_report.count(id)) continue;
        const FirstReport& r = first_report.at(id);
        in_flight_here += (f - r.fraction) * cost_of.at(id);
        if (f > r.fraction) {
          const double left = (1.0 - f) * std::chrono::duration<double>(now - r.at).count() / (f - r.fraction);
          board.slowest_job_seconds_left = std::fmax(board.slowest_job_seconds_left, left);  // NaN-aware
        }
      }
      board.elapsed_seconds = std::chrono::duration<double>(now - start).count();
      board.fraction_done = cost_total > 0 ? (cost_done + in_flight) / cost_total : 1.0;
      board.fraction_this_session = cost_total > 0 ? (cost_done_here + in_flight_here) / cost_total : 1.0;
      if (events.progress) events.progress(board);
      last_report = now;
    }
    if (!busy) std::this_thread::sleep_for(kPollInterval);
  }
  return board.pending + interrupted;
}

void RunWorker(Transport& transport, const JobRunner& run) {
  transport.Send(0, Tag::kReady, "");
  for (;;) {
    std::optional<Message> m;
    while (!(m = transport.Poll(0))) std::this_thread::sleep_for(kPollInterval);
    if (m->tag == Tag::kStop) return;
    const JobMessage message = ParseJobMessage(m->text);
    const JobDef& job = message.job;
    const std::string id = JobId(job);
    ScheduleDef def;
    def.analysis = message.analysis;
    def.checkpoint_seconds = message.checkpoint_seconds;
    def.keep_states_every = message.keep_states_every;
    auto last = Clock::time_point{};  // the first report (where the job starts) always goes
    std::optional<RunStatus> status;
    try {
      status = run(job, def, transport.rank(), [&](double fraction) {
        const auto now = Clock::now();
        if (now - last < std::chrono::seconds(2)) return;
        last = now;
        transport.Send(0, Tag::kProgress, id + " " + std::to_string(fraction));
      });
    } catch (const std::exception& e) {
      transport.Send(0, Tag::kFault, id + " " + e.what());  // the master ends the campaign
      return;
    }
    transport.Send(0, Tag::kStored, id + " " + (status ? ToString(*status) : "interrupted"));
    transport.Send(0, Tag::kReady, "");
  }
}

void StopWorkers(Transport& transport) {
  int stopped = 0;
  while (stopped < transport.size() - 1) {
    if (auto m = transport.Poll()) {
      if (m->tag == Tag::kReady) transport.Send(m->source, Tag::kStop, ""), ++stopped;
    } else {
      std::this_thread::sleep_for(kPollInterval);
    }
  }
}

}  // namespace ss
