// The predicate skills (blocked?, end-of-face?, active-slip?) and the token skills, and the registry.
#include <cmath>

#include "sim/behaviours/behaviour.hpp"
#include "sim/behaviours/motion_skills.hpp"

namespace iinv::sim {

namespace {

Status answer(bool value) { return value ? Status::success : Status::failure; }

// Impediment: the drive is commanded but the wheels barely turn (the motor is at its force limit).
class Blocked : public Behaviour {
 public:
  explicit Blocked(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    const bool stalled = io.drive_in_effect() && std::abs(io.commanded_speed()) > 0.0 &&
                         std::abs(io.wheel_speed()) < settings_.blocked_speed_fraction * std::abs(io.commanded_speed());
    stalled_time_ = stalled ? stalled_time_ + io.time_step() : 0.0;
    return answer(stalled_time_ >= settings_.blocked_time);
  }

 private:
  BehaviourSettings settings_;
  double stalled_time_ = 0.0;
};

// Contact break: the bumper touched and has been free for contact_break_time.
class EndOfFace : public Behaviour {
 public:
  explicit EndOfFace(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    if (io.bumper().mode != 0) {
      had_contact_ = true;
      free_time_ = 0.0;
    } else {
      free_time_ += io.time_step();
    }
    return answer(had_contact_ && free_time_ >= settings_.contact_break_time);
  }

 private:
  BehaviourSettings settings_;
  bool had_contact_ = false;
  double free_time_ = 0.0;
};

// A stationary robot senses relative motion at its contact (the bumper as slip sensor).
class ActiveSlip : public Behaviour {
 public:
  explicit ActiveSlip(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    const BumperReading reading = io.bumper();
    return answer(reading.mode != 0 && reading.contact_slip_speed > settings_.slip_speed);
  }

 private:
  BehaviourSettings settings_;
};

// Hands the token to the label's agent, or to the ring successor when there is no label.
class PassToken : public Behaviour {
 public:
  PassToken(const BehaviourSettings& settings, std::string label) : settings_(settings), label_(std::move(label)) {}
  Status tick(AgentIo& io) override {
    const std::string to = label_.empty() ? io.ring_successor() : label_;
    if (to.empty()) return Status::failure;
    io.send(to, "token", settings_.token_bits);
    return Status::success;
  }

 private:
  BehaviourSettings settings_;
  std::string label_;
};

class ReceiveToken : public Behaviour {
 public:
  Status tick(AgentIo& io) override { return io.receive("token") ? Status::success : Status::running; }
};

}  // namespace

BehaviourRegistry standard_behaviours(const BehaviourSettings& settings) {
  BehaviourRegistry registry;
  registry.add("prim-push", [settings](const std::string&) { return make_prim_push(settings); });
  registry.add("align", [settings](const std::string&) { return make_align(settings); });
  registry.add("push-track", [settings](const std::string&) { return make_push_track(settings); });
  registry.add("steer", [settings](const std::string&) { return make_steer(settings); });
  registry.add("guarded-move", [settings](const std::string&) { return make_guarded_move(settings); });
  registry.add("spin", [settings](const std::string&) { return make_spin(settings); });
  registry.add("graze", [settings](const std::string&) { return make_graze(settings); });
  registry.add("goto", [settings](const std::string& label) { return make_goto(settings, label); });
  registry.add("wait", [](const std::string&) { return make_wait(); });
  registry.add("blocked?", [settings](const std::string&) { return std::make_unique<Blocked>(settings); });
  registry.add("end-of-face?", [settings](const std::string&) { return std::make_unique<EndOfFace>(settings); });
  registry.add("active-slip?", [settings](const std::string&) { return std::make_unique<ActiveSlip>(settings); });
  registry.add("pass-token", [settings](const std::string& label) { return std::make_unique<PassToken>(settings, label); });
  registry.add("receive-token", [](const std::string&) { return std::make_unique<ReceiveToken>(); });
  return registry;
}

}  // namespace iinv::sim
