// How the master and its workers talk: short text messages with a tag, sent and polled.
// Rank 0 is the master. Two implementations: MpiTransport for campaigns (the only file that
// includes mpi.h), InProcessNetwork for the scheduler's unit tests (ranks as threads).
#pragma once

#include <optional>
#include <string>

namespace ss {

enum class Tag : int {
  kReady = 1,  // worker -> master: give me a job
  kJob,        // master -> worker: the job and its settings (JSON)
  kStop,       // master -> worker: nothing more, exit
  kProgress,   // worker -> master: "<job id> <fraction done>"
  kStored,     // worker -> master: "<job id> <status>" or "<job id> interrupted"
  kFault,      // worker -> master: "<job id> <why>": the job could not be stored (a full disk)
};

constexpr int kAnyRank = -1;

struct Message {
  int source;
  Tag tag;
  std::string text;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;  // ranks, the master included
  virtual void Send(int to, Tag tag, const std::string& text) = 0;
  // The oldest message waiting from `from` (any rank with kAnyRank), received; nothing if none
  // is waiting. Never blocks: a blocking MPI_Recv busy-polls a core in Open MPI.
  virtual std::optional<Message> Poll(int from = kAnyRank) = 0;
};

}  // namespace ss
