// The predicate skills (blocked?, end-of-face?, active-slip?, schedule-done?): conditions a program asks.
//
// Predicates read the robot's sensor circuits through AgentIo (a stall timer on the force sensor, the
// bumper's contact debounce), not private timers: a condition is evaluated only when the program reaches
// it, so a timer inside the predicate would count evaluations, not time.
#include "sim/behaviours/predicate_skills.hpp"

#include <cmath>

namespace iinv::sim {

namespace {

Status answer(bool value) { return value ? Status::success : Status::failure; }

// Impediment: the drive has been at its force limit (wheels barely turning under command) for a while.
class Blocked : public Behaviour {
 public:
  explicit Blocked(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override { return answer(io.time_at_force_limit() >= settings_.blocked_time); }

 private:
  BehaviourSettings settings_;
};

// The object is held (the paper's immobilised object): blocked?, and since the robot last stood still (it
// waited for its turn) its drive has not run free for one control period, one prim-push: its push moved
// nothing before it stalled.
class Immobilised : public Behaviour {
 public:
  explicit Immobilised(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    return answer(io.time_at_force_limit() >= settings_.blocked_time &&
                  io.free_drive_time() < settings_.control_period);
  }

 private:
  BehaviourSettings settings_;
};

// Contact break: the bumper touched before and has been free for contact_break_time.
class EndOfFace : public Behaviour {
 public:
  explicit EndOfFace(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    const double free_for = io.time_since_contact();
    return answer(std::isfinite(free_for) && free_for >= settings_.contact_break_time);
  }

 private:
  BehaviourSettings settings_;
};

// A stationary robot senses relative motion at its contact (the paper): the slip sensor reads the
// contact's tangential speed, and a robot whose drive is pushing reads no slip (its contact slides along
// the face by design while it tracks it).
class ActiveSlip : public Behaviour {
 public:
  explicit ActiveSlip(const BehaviourSettings& settings) : settings_(settings) {}
  Status tick(AgentIo& io) override {
    const double slip = io.contact_slip_speed();
    return answer(!io.drive_in_effect() && slip > settings_.slip_speed);
  }

 private:
  BehaviourSettings settings_;
};

// Position termination from the schedule: this turn's planned push distance, measured by odometry from
// the moment the condition was armed. A robot whose schedule is used up is done at once. A turn also
// ends after schedule_time_factor times its planned duration (counted in control ticks).
class ScheduleDone : public Behaviour {
 public:
  explicit ScheduleDone(const BehaviourSettings& settings) : settings_(settings) {}
  void start(AgentIo& io) override {
    start_distance_ = io.odometry_distance();
    elapsed_ = 0.0;
    fired_ = false;
  }
  Status tick(AgentIo& io) override {
    if (fired_) return Status::success;
    const PushSchedule* schedule = io.schedule();
    if (!schedule || io.schedule_step() >= schedule->push_distances.size()) return Status::success;
    const double planned = schedule->push_distances[io.schedule_step()];
    elapsed_ += io.time_step();
    const bool done = std::abs(io.odometry_distance() - start_distance_) >= planned ||
                      elapsed_ >= settings_.schedule_time_factor * planned / settings_.push_speed;
    if (done) {
      io.advance_schedule();
      fired_ = true;
    }
    return answer(done);
  }

 private:
  BehaviourSettings settings_;
  double start_distance_ = 0.0;
  double elapsed_ = 0.0;
  bool fired_ = false;
};

}  // namespace

std::unique_ptr<Behaviour> make_blocked(const BehaviourSettings& settings) {
  return std::make_unique<Blocked>(settings);
}
std::unique_ptr<Behaviour> make_immobilised(const BehaviourSettings& settings) {
  return std::make_unique<Immobilised>(settings);
}
std::unique_ptr<Behaviour> make_end_of_face(const BehaviourSettings& settings) {
  return std::make_unique<EndOfFace>(settings);
}
std::unique_ptr<Behaviour> make_active_slip(const BehaviourSettings& settings) {
  return std::make_unique<ActiveSlip>(settings);
}
std::unique_ptr<Behaviour> make_schedule_done(const BehaviourSettings& settings) {
  return std::make_unique<ScheduleDone>(settings);
}

}  // namespace iinv::sim
