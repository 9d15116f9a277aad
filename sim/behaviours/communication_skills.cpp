// The communication skills (pass-token, receive-token, signal, signalled?, coordinate): what robots and the
// global controller say to each other over the spec's links, each message counted in bits.
#include "sim/behaviours/communication_skills.hpp"

#include <set>

namespace iinv::sim {

namespace {

Status answer(bool value) { return value ? Status::success : Status::failure; }

// Hands the token to the label's agent, or to the successor on the agent's ring (its first link).
class PassToken : public Behaviour {
 public:
  PassToken(const BehaviourSettings& settings, std::string label) : settings_(settings), label_(std::move(label)) {}
  Status tick(AgentIo& io) override {
    const std::string to = !label_.empty() ? label_ : io.link_targets().empty() ? std::string{} : io.link_targets()[0];
    if (to.empty()) return Status::failure;
    return io.send(to, "token", settings_.token_bits) ? Status::success : Status::running;
  }

 private:
  BehaviourSettings settings_;
  std::string label_;
};

// A predicate: the token has arrived (and is taken).
class ReceiveToken : public Behaviour {
 public:
  Status tick(AgentIo& io) override { return answer(io.receive("token")); }
};

// A robot's signal to the global controller (its only link), retried until the round allows it. Its one
// bit says whether it answers the controller's last signal (an activation or a stop: "my turn is over",
// value 1) or is sent unasked (value 0: "arrived", or "the slip I sensed has stopped"). Without it, a slip
// report sent just as the controller activated that robot read as the end of its turn: the controller
// activated the next robot while the first, taking its activation, pushed too, and the two pushed against
// each other until both schedules timed out (global-offline's stops at about 81 degrees).
class Signal : public Behaviour {
 public:
  explicit Signal(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    if (io.link_targets().empty()) return Status::failure;
    const std::uint64_t answer_bit = io.answering("signal") ? 1 : 0;
    return io.send(io.link_targets()[0], "signal", settings_.signal_bits, answer_bit) ? Status::success
                                                                                      : Status::running;
  }

 private:
  BehaviourSettings settings_;
};

// A predicate: the controller's signal has arrived (and is taken).
class Signalled : public Behaviour {
 public:
  Status tick(AgentIo& io) override { return answer(io.receive("signal")); }
};

// The global controller's loop (the paper, protocol 1). Once every robot has reported (it reached its
// contact point), it activates the robots in schedule order, one at a time. A signal from the active robot
// that answers its activation means its turn ended (position termination): the next one is activated. A
// signal from a stationary robot means the slip it sensed has stopped: the object is jammed between the robots, which
// ends the step, so the controller signals the active robot to stop (its program pushes until schedule-done? or
// signalled?) and waits for its reply (the link's 2 bits: activate or stop). A signal sent no later than the activation
// predates it; stationary robots' reports within `jam_settle_rounds` radio rounds of an activation are
// about the end of the previous turn. The order is the controller's wiring (its links, in the spec's
// order). State persists across the repeat's restarts: the controller's program is one loop.
class Coordinate : public Behaviour {
 public:
  explicit Coordinate(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    io.use_controller();
    const double round = io.round();
    const auto& robots = io.link_targets();
    if (robots.empty()) return Status::failure;
    while (auto message = io.receive_message("signal")) {
      reported_.insert(message->from);
      if (active_ < 0 || message->time <= activated_at_) continue;
      if (message->from == robots[static_cast<std::size_t>(active_)]) {
        // The active robot's unasked report predates its activation (it was still waiting out a slip).
        if (message->value == 1) turn_over_ = true;
      } else if (message->time > activated_at_ + settings_.jam_settle_rounds * round) jammed_ = true;
    }
    if (pending_ < 0) {
      if (active_ < 0 && reported_.size() == robots.size()) pending_ = 0;
      else if (active_ >= 0 && turn_over_) pending_ = (active_ + 1) % static_cast<int>(robots.size());
    }
    if (pending_ >= 0) {
      if (io.send(robots[static_cast<std::size_t>(pending_)], "signal", settings_.signal_bits)) {
        active_ = pending_;
        pending_ = -1;
        turn_over_ = jammed_ = stop_sent_ = false;
        activated_at_ = io.last_send_time();
      }
    } else if (active_ >= 0 && jammed_ && !stop_sent_ && !turn_over_) {
      stop_sent_ = io.send(robots[static_cast<std::size_t>(active_)], "signal", settings_.signal_bits);
    }
    return Status::success;
  }

 private:
  BehaviourSettings settings_;
  std::set<std::string> reported_;
  int active_ = -1;
  int pending_ = -1;
  bool turn_over_ = false;
  bool jammed_ = false;
  bool stop_sent_ = false;
  double activated_at_ = 0.0;
};

}  // namespace

std::unique_ptr<Behaviour> make_pass_token(const BehaviourSettings& settings, const std::string& label) {
  return std::make_unique<PassToken>(settings, label);
}
std::unique_ptr<Behaviour> make_receive_token() { return std::make_unique<ReceiveToken>(); }
std::unique_ptr<Behaviour> make_signal(const BehaviourSettings& settings) { return std::make_unique<Signal>(settings); }
std::unique_ptr<Behaviour> make_signalled() { return std::make_unique<Signalled>(); }
std::unique_ptr<Behaviour> make_coordinate(const BehaviourSettings& settings) {
  return std::make_unique<Coordinate>(settings);
}

}  // namespace iinv::sim
