#include "campaign/exec/in_process_transport.h"

namespace ss {

class InProcessNetwork::Endpoint : public Transport {
 public:
  Endpoint(InProcessNetwork& network, int rank) : network_(network), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(network_.mailboxes_.size()); }
  void Send(int to, Tag tag, const std::string& text) override {
    Mailbox& box = network_.mailboxes_.at(to);
    std::lock_guard<std::mutex> lock(box.mutex);
    box.messages.push_back({rank_, tag, text});
  }
  std::optional<Message> Poll(int from) override {
    Mailbox& box = network_.mailboxes_.at(rank_);
    std::lock_guard<std::mutex> lock(box.mutex);
    for (auto it = box.messages.begin(); it != box.messages.end(); ++it) {
      if (from != kAnyRank && it->source != from) continue;
      Message m = std::move(*it);
      box.messages.erase(it);
      return m;
    }
    return std::nullopt;
  }

 private:
  InProcessNetwork& network_;
  int rank_;
};

InProcessNetwork::InProcessNetwork(int size) : mailboxes_(size) {
  for (int r = 0; r < size; ++r) endpoints_.push_back(std::make_unique<Endpoint>(*this, r));
}

InProcessNetwork::~InProcessNetwork() = default;

Transport& InProcessNetwork::rank(int r) { return *endpoints_.at(r); }

}  // namespace ss
