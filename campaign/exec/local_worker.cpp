#include "campaign/exec/local_worker.h"

#include "campaign/spec/job_json.h"

namespace ss {

LocalWorker::LocalWorker(JobRunner run, ScheduleDef def)
    : run_(std::move(run)), def_(std::move(def)), thread_([this] { Loop(); }) {}

LocalWorker::~LocalWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool LocalWorker::idle() {
  std::lock_guard<std::mutex> lock(mutex_);
  return !job_ && !busy_;
}

void LocalWorker::Give(const JobDef& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
  }
  wake_.notify_all();
}

std::vector<Message> LocalWorker::TakeEvents() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Message> events(events_.begin(), events_.end());
  events_.clear();
  return events;
}

void LocalWorker::Loop() {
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
    Message outcome{0, Tag::kStored, id + " "};
    try {
      const std::optional<RunStatus> status = run_(job, def_, 0, [&](double fraction) {
        std::lock_guard<std::mutex> lock(mutex_);
        events_.push_back({0, Tag::kProgress, id + " " + std::to_string(fraction)});
      });
      outcome.text += status ? ToString(*status) : "interrupted";
    } catch (const std::exception& e) {  // not stored: the master ends the campaign
      outcome = {0, Tag::kFault, id + " " + e.what()};
    }
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(outcome));
    busy_ = false;
  }
}

}  // namespace ss
