// Rank 0's own worker: a thread that runs one job at a time for the master. The two talk
// through this mailbox, and only the master's thread calls MPI (MPI_THREAD_FUNNELED).
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "campaign/exec/scheduler.h"

namespace ss {

class LocalWorker {
 public:
  LocalWorker(JobRunner run, ScheduleDef def);
  ~LocalWorker();  // waits for the running job
  LocalWorker(const LocalWorker&) = delete;
  LocalWorker& operator=(const LocalWorker&) = delete;

  bool idle();
  void Give(const JobDef& job);
  // What happened since the last call, as the messages a remote worker would have sent.
  std::vector<Message> TakeEvents();

 private:
  void Loop();

  JobRunner run_;
  ScheduleDef def_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<JobDef> job_;
  bool busy_ = false, stop_ = false;
  std::deque<Message> events_;
  std::thread thread_;  // last: it starts once everything above exists
};

}  // namespace ss
