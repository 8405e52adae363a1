#include "campaign/exec/scheduler.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "campaign/spec/analysis_json.h"
#include "campaign/spec/job_json.h"
#include "campaign/app/progress_line.h"
#include "campaign/exec/resumable_run.h"
#include "campaign/exec/stop_request.h"
#include "campaign/spec/sweep.h"

namespace ss {

namespace {

enum Tag : int { kReady = 1, kJob, kStop, kProgress, kStored };
constexpr auto kPollInterval = std::chrono::milliseconds(20);

using json = nlohmann::json;

void Send(int rank, Tag tag, const std::string& text) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, rank, tag, MPI_COMM_WORLD);
}

// A message waiting from anyone, received; nothing if none is waiting.
struct Message {
  int source, tag;
  std::string text;
};
std::optional<Message> Poll(int source = MPI_ANY_SOURCE) {
  int waiting = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
  if (!waiting) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_CHAR, &size);
  std::string text(size, '\0');
  MPI_Recv(text.data(), size, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return Message{status.MPI_SOURCE, status.MPI_TAG, std::move(text)};
}

int WorldSize() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

// Rank 0's own worker thread and the master talk through this mailbox; only the main thread
// calls MPI (MPI_THREAD_FUNNELED).
class LocalWorker {
 public:
  LocalWorker(const RunStore& store, const ScheduleDef& def)
      : store_(store), def_(def), thread_([this] { Loop(); }) {}
  ~LocalWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  bool idle() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !job_ && !busy_;
  }
  void Give(const JobDef& job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = job;
    }
    wake_.notify_all();
  }
  std::vector<Message> TakeEvents() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Message> events(events_.begin(), events_.end());
    events_.clear();
    return events;
  }

 private:
  void Loop() {
    for (;;) {
      JobDef job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || job_; });
        if (stop_) return;
        job = *job_;
        job_.reset();
        busy_ = true;
      }
      const std::string id = JobId(job);
      const std::string status = ExecuteJob(job, def_, store_, 0, [&](double fraction) {
        std::lock_guard<std::mutex> lock(mutex_);
        events_.push_back({0, kProgress, id + " " + std::to_string(fraction)});
      });
      std::lock_guard<std::mutex> lock(mutex_);
      events_.push_back({0, kStored, id + " " + status});
      busy_ = false;
    }
  }

  const RunStore& store_;
  ScheduleDef def_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<JobDef> job_;
  bool busy_ = false, stop_ = false;
  std::deque<Message> events_;
  std::thread thread_;
};

// What the master knows of the campaign, printed as one status line.
struct Board {
  std::size_t total = 0, done = 0, failed = 0, interrupted = 0, pending = 0;
  std::map<std::string, double> running;  // job id -> fraction
  std::map<std::string, double> cost_of;  // job id -> EstimatedCost
  double cost_total = 0.0, cost_done = 0.0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  void Print() const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double in_flight = 0.0;  // estimated cost already spent on running jobs
    for (const auto& [id, f] : running) in_flight += f * cost_of.at(id);
    const double progress = cost_total > 0 ? (cost_done + in_flight) / cost_total : 1.0;
    std::fprintf(stderr, "[%s] done %zu  failed %zu  running %zu  pending %zu", FormatDuration(elapsed).c_str(),
                 done, failed, running.size(), pending);
    for (const auto& [id, f] : running) std::fprintf(stderr, "  %.6s %3.0f%%", id.c_str(), 100.0 * f);
    std::fprintf(stderr, "  | left %s\n",
                 progress > 0 ? FormatDuration(elapsed * (1.0 - progress) / progress).c_str() : "?");
  }
};

}  // namespace

std::string ExecuteJob(const JobDef& job, const ScheduleDef& def, const RunStore& store, int rank,
                       const std::function<void(double)>& progress) {
  const std::string id = JobId(job);
  RunMeta meta{HostName(), rank, UtcNow(), ""};
  ResumableRunDef resumable;
  resumable.checkpoint_path = store.CheckpointPathOf(id);
  resumable.checkpoint_seconds = def.checkpoint_seconds;
  resumable.progress = [&](const RunProgress& p) { progress(double(p.step) / p.total_steps); };
  resumable.log = [&](const std::string& line) { std::fprintf(stderr, "job %s: %s\n", id.c_str(), line.c_str()); };
  RunOutput out;
  try {
    std::optional<RunOutput> finished = RunResumable(job, resumable);
    if (!finished) return "interrupted";
    out = std::move(*finished);
  } catch (const std::exception& e) {
    out = RunOutput{};
    out.status = RunStatus::kFailed;
    out.reason = e.what();
  }
  meta.end_time = UtcNow();
  store.Write(job, out, meta, def.analysis);
  RemoveCheckpoints(resumable.checkpoint_path);
  return ToString(out.status);
}

std::size_t RunMaster(const std::vector<JobDef>& pending_in, const RunStore& store, const ScheduleDef& def,
                      const SchedulerEvents& events) {
  std::vector<JobDef> pending = pending_in;
  // Longest first, so the campaign does not end waiting on one long job.
  std::stable_sort(pending.begin(), pending.end(),
                   [](const JobDef& a, const JobDef& b) { return EstimatedCost(a) > EstimatedCost(b); });
  std::deque<JobDef> queue(pending.begin(), pending.end());
  Board board;
  board.total = board.pending = queue.size();
  for (const JobDef& job : queue) {
    board.cost_of[JobId(job)] = EstimatedCost(job);
    board.cost_total += EstimatedCost(job);
  }
  const json settings = {{"analysis", AnalysisToJson(def.analysis)}, {"checkpoint_seconds", def.checkpoint_seconds}};

  const int size = WorldSize();
  int stopped_workers = 0;
  LocalWorker local(store, def);
  bool stopping = false;
  auto last_print = std::chrono::steady_clock::now() - std::chrono::hours(1);

  auto handle = [&](const Message& m) {
    const auto space = m.text.find(' ');
    const std::string id = m.text.substr(0, space), rest = m.text.substr(space + 1);
    if (m.tag == kProgress) {
      board.running[id] = std::stod(rest);
    } else if (m.tag == kStored && rest == "interrupted") {
      board.running.erase(id);
      ++board.interrupted;
    } else if (m.tag == kStored) {
      board.running.erase(id);
      ++(rest == "done" ? board.done : board.failed);
      board.cost_done += board.cost_of[id];
      if (events.stored) events.stored(id, rest);
      last_print = {};
    }
  };

  auto take_next = [&] {
    const JobDef job = queue.front();
    queue.pop_front();
    --board.pending;
    board.running[JobId(job)] = 0.0;
    return job;
  };

  while (!queue.empty() || !board.running.empty() || stopped_workers < size - 1) {
    bool busy = false;
    if (StopRequested() && !stopping) {
      // Hand out nothing more; running jobs stop at their next save point and report back.
      stopping = true;
      board.pending = queue.size();
      queue.clear();
      last_print = {};
    }
    for (const Message& m : local.TakeEvents()) handle(m), busy = true;
    if (!queue.empty() && local.idle()) {
      local.Give(take_next());  // rank 0's own thread takes a job too
      busy = true;
    }
    while (auto m = Poll()) {
      busy = true;
      if (m->tag == kReady) {
        if (queue.empty()) {
          Send(m->source, kStop, "");
          ++stopped_workers;
        } else {
          json message = settings;
          message["job"] = CanonicalJson(take_next());
          Send(m->source, kJob, message.dump());
        }
      } else {
        handle(*m);
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print > std::chrono::seconds(10)) {
      board.Print();
      last_print = now;
    }
    if (!busy) std::this_thread::sleep_for(kPollInterval);
  }
  return board.pending + board.interrupted;
}

void RunWorker(const RunStore& store) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Send(0, kReady, "");
  for (;;) {
    std::optional<Message> m;
    while (!(m = Poll(0))) std::this_thread::sleep_for(kPollInterval);
    if (m->tag == kStop) return;
    const json message = json::parse(m->text);
    const JobDef job = JobFromJson(message.at("job"));
    const std::string id = JobId(job);
    auto last = std::chrono::steady_clock::now();
    ScheduleDef def;
    std::vector<std::string> problems;  // none: the master sends what it parsed
    def.analysis = AnalysisFromJson(message.at("analysis"), problems);
    def.checkpoint_seconds = message.at("checkpoint_seconds");
    const std::string status = ExecuteJob(job, def, store, rank,
                                          [&](double fraction) {
                                            const auto now = std::chrono::steady_clock::now();
                                            if (now - last < std::chrono::seconds(2)) return;
                                            last = now;
                                            Send(0, kProgress, id + " " + std::to_string(fraction));
                                          });
    Send(0, kStored, id + " " + status);
    Send(0, kReady, "");
  }
}

void StopWorkers() {
  const int size = WorldSize();
  int stopped = 0;
  while (stopped < size - 1) {
    if (auto m = Poll()) {
      if (m->tag == kReady) Send(m->source, kStop, ""), ++stopped;
    } else {
      std::this_thread::sleep_for(kPollInterval);
    }
  }
}

}  // namespace ss
