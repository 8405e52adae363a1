// Ranks as threads of one process, talking through mailboxes: the scheduler's logic runs in a
// unit test exactly as under mpirun, without MPI.
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "campaign/exec/transport.h"

namespace ss {

class InProcessNetwork {
 public:
  explicit InProcessNetwork(int size);
  ~InProcessNetwork();
  // Rank r's end of the network; each rank's thread uses its own.
  Transport& rank(int r);

 private:
  class Endpoint;
  struct Mailbox {
    std::mutex mutex;
    std::deque<Message> messages;  // in the order sent
  };
  std::vector<Mailbox> mailboxes_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
};

}  // namespace ss
