// The Transport of a campaign: MPI_COMM_WORLD. Constructing it initialises MPI, destroying it
// finalises MPI; one per process.
#pragma once

#include "campaign/exec/transport.h"

namespace ss {

class MpiTransport : public Transport {
 public:
  // Throws std::runtime_error when the MPI library cannot give MPI_THREAD_FUNNELED: rank 0 runs
  // jobs on a second thread (which never calls MPI).
  MpiTransport();
  ~MpiTransport() override;
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void Send(int to, Tag tag, const std::string& text) override;
  std::optional<Message> Poll(int from = kAnyRank) override;
  // Ends every rank of the job with this exit code (mpirun would otherwise wait for them).
  [[noreturn]] void Abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace ss
