#pragma once
/// The simulated communication medium: every message (token, controller signal) goes through it, and it
/// counts messages and bits per sender and per directed pair, for comparison with a spec's channels.
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace iinv::sim {

struct Message {
  std::string from;
  std::string to;
  std::string label;
  std::uint64_t bits = 0;
  double time = 0.0;
  std::uint64_t value = 0;  ///< the content, within `bits` (a controller signal: which of its meanings)
};

class Channel {
 public:
  void send(Message message) {
    sent_.push_back(message);
    inboxes_[message.to].push_back(std::move(message));
  }
  /// Puts a message in an inbox without counting it as sent (a token placed before the run starts).
  void deliver_initial(Message message) { inboxes_[message.to].push_back(std::move(message)); }
  /// Takes the oldest message for `agent` with `label` (any label when empty); false when none.
  bool receive(const std::string& agent, const std::string& label, Message* out = nullptr) {
    auto& inbox = inboxes_[agent];
    for (auto it = inbox.begin(); it != inbox.end(); ++it)
      if (label.empty() || it->label == label) {
        if (out) *out = *it;
        inbox.erase(it);
        return true;
      }
    return false;
  }
  const std::vector<Message>& sent() const { return sent_; }
  std::uint64_t message_count() const { return sent_.size(); }
  std::uint64_t bit_count() const {
    std::uint64_t total = 0;
    for (const auto& message : sent_) total += message.bits;
    return total;
  }

 private:
  std::vector<Message> sent_;
  std::map<std::string, std::deque<Message>> inboxes_;
};

}  // namespace iinv::sim
