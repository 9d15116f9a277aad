#include "sim/behaviours/motion_skills.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace iinv::sim {

namespace {

// Counts control ticks so a behaviour can run for a period without reading a clock resource: the
// controller's own loop rate is part of the robot, not a sensor.
class Period {
 public:
  explicit Period(double seconds) : seconds_(seconds) {}
  void restart() { elapsed_ = 0.0; }
  bool advance(const AgentIo& io) {
    elapsed_ += io.time_step();
    return elapsed_ >= seconds_;
  }
  double elapsed() const { return elapsed_; }

 private:
  double seconds_;
  double elapsed_ = 0.0;
};

// Turn toward the contact so that it sits in mode 8 (straight ahead); true when centred or no contact.
bool align_step(AgentIo& io, const BehaviourSettings& settings) {
  const BumperReading reading = io.bumper();
  if (reading.mode == 0 || reading.mode == 8) {
    io.hold_heading();
    return true;
  }
  io.steer(settings.align_gain * bumper_mode_angle(reading.mode));
  return false;
}

class PrimPush : public Behaviour {
 public:
  explicit PrimPush(const BehaviourSettings& settings) : settings_(settings), period_(settings.control_period) {}
  void start(AgentIo&) override { period_.restart(); }
  Status tick(AgentIo& io) override {
    io.drive(settings_.push_speed);
    return period_.advance(io) ? Status::success : Status::running;
  }

 private:
  BehaviourSettings settings_;
  Period period_;
};

class Align : public Behaviour {
 public:
  explicit Align(const BehaviourSettings& settings) : settings_(settings), period_(settings.control_period) {}
  void start(AgentIo&) override { period_.restart(); }
  Status tick(AgentIo& io) override {
    const bool centred = align_step(io, settings_);
    return centred || period_.advance(io) ? Status::success : Status::running;
  }

 private:
  BehaviourSettings settings_;
  Period period_;
};

// Pushing while tracking the face: prim-push and align at once for one control period.
class PushTrack : public Behaviour {
 public:
  explicit PushTrack(const BehaviourSettings& settings) : settings_(settings), period_(settings.control_period) {}
  void start(AgentIo&) override { period_.restart(); }
  Status tick(AgentIo& io) override {
    io.drive(settings_.push_speed);
    align_step(io, settings_);
    return period_.advance(io) ? Status::success : Status::running;
  }

 private:
  BehaviourSettings settings_;
  Period period_;
};

// Follows the a priori path with the wheel heading only; the drive stays unpowered (back-drivable).
// The heading servo tracks h0 + integral of curvature over arc length; the arc length comes from
// odometry when the agent has it, else from the path's nominal speed and the control loop's ticks.
// Moving backwards (the Steerer faces the box and is pushed), the motion direction is heading + pi and
// turns with the same sign as the heading. Outside the allowed contact modes (S-curve restriction) it
// holds its heading (drives straight).
class Steer : public Behaviour {
 public:
  explicit Steer(const BehaviourSettings& settings)
      : use_odometry_(settings.steer_reads_odometry), heading_gain_(settings.steer_heading_gain) {}
  void start(AgentIo& io) override {
    target_heading_ = io.heading();
    last_arc_ = arc_length(io);
  }
  Status tick(AgentIo& io) override {
    const PathInfo* path = io.path();
    if (!path) return Status::failure;
    const double arc = arc_length(io);
    const double step = std::abs(arc - last_arc_);
    last_arc_ = arc;
    bool follow = true;
    if (path->good_mode_low > 1 || path->good_mode_high < 15) {
      const int mode = io.bumper().mode;
      follow = mode >= path->good_mode_low && mode <= path->good_mode_high;
    }
    travelled_ += step;
    if (follow) target_heading_ += path->curvature(travelled_) * step;
    const double error = wrap_angle(target_heading_ - io.heading());
    io.steer(heading_gain_ * error + (follow ? path->curvature(travelled_) * step / io.time_step() : 0.0));
    return travelled_ >= path->length ? Status::success : Status::running;
  }

 private:
  double arc_length(AgentIo& io) {
    if (use_odometry_) return io.odometry_distance();
    ticks_ += 1;
    const PathInfo* path = io.path();
    return path ? ticks_ * io.time_step() * path->nominal_speed : 0.0;
  }
  bool use_odometry_;
  double heading_gain_;
  double target_heading_ = 0.0;
  double last_arc_ = 0.0;
  double travelled_ = 0.0;
  double ticks_ = 0.0;
};

// Moves toward the object until the bumper touches. Before any contact that is straight ahead (robots
// start facing it); after a contact break it is where the bumper last touched: the robot first turns by
// the last contact's bumper angle less its own turn since (steering encoder). Driving along whatever
// heading it had instead sent a robot whose contact had turned it (compliant steering) straight away from
// the object, for the whole search timeout (synch-online's stops at about 45 degrees).
class GuardedMove : public Behaviour {
 public:
  explicit GuardedMove(const BehaviourSettings& settings) : settings_(settings), period_(settings.search_timeout) {}
  void start(AgentIo& io) override {
    period_.restart();
    target_heading_ = io.heading() + io.turn_to_last_contact();
  }
  Status tick(AgentIo& io) override {
    if (io.bumper().mode != 0) return Status::success;
    const double error = wrap_angle(target_heading_ - io.heading());
    io.steer(4.0 * error);
    if (std::abs(error) < radians(10.0)) io.drive(settings_.search_speed);
    return period_.advance(io) ? Status::failure : Status::running;
  }

 private:
  BehaviourSettings settings_;
  Period period_;
  double target_heading_ = 0.0;
};

// Drives on a circle of radius search_speed / spin_rate until the bumper touches again, turning toward
// the side where the bumper last touched (the face the robot slid off lies that way).
class Spin : public Behaviour {
 public:
  explicit Spin(const BehaviourSettings& settings) : settings_(settings), period_(settings.search_timeout) {}
  void start(AgentIo& io) override {
    period_.restart();
    const int last = io.last_contact_mode();
    direction_ = last != 0 && last < 8 ? -1.0 : 1.0;
  }
  Status tick(AgentIo& io) override {
    if (period_.elapsed() > 0.5 && io.bumper().mode != 0) return Status::success;
    io.drive(settings_.search_speed);
    io.steer(direction_ * settings_.spin_rate);
    return period_.advance(io) ? Status::failure : Status::running;
  }

 private:
  BehaviourSettings settings_;
  Period period_;
  double direction_ = 1.0;
};

// Re-contacts the face farther from the object's centre (a longer moment arm) after an impediment:
// backs off, turns near-parallel to the face (graze_angle toward it) on the side away from the centre, and
// drives until the bumper touches; then turns to face the contact. It fails when the sonar, pointed where
// the face was, reads more than graze_miss_range (the robot passed the end of the face), or on timeout.
// The side comes from the robot's own turn while it pushed (steering encoder): a face that turned
// counter-clockwise under the push has the object's centre on the robot's left, so the longer arm is to the
// right. (Turning toward the last contact mode instead grazed toward the centre: align keeps the contact in
// mode 8, and the default side shortened the arm.)
class Graze : public Behaviour {
 public:
  explicit Graze(const BehaviourSettings& settings) : settings_(settings), period_(settings.search_timeout) {}
  void start(AgentIo& io) override {
    period_.restart();
    phase_ = Phase::back_off;
    phase_time_ = 0.0;
    const double turn = io.turn_during_contact();
    side_ = turn > 0.0 ? -1.0 : 1.0;
    face_heading_ = io.heading();
    target_heading_ = face_heading_ + side_ * (std::numbers::pi / 2 - settings_.graze_angle);
  }
  Status tick(AgentIo& io) override {
    phase_time_ += io.time_step();
    if (period_.advance(io)) return Status::failure;
    switch (phase_) {
      case Phase::back_off:
        io.drive(-settings_.search_speed);
        io.hold_heading();
        if (phase_time_ >= settings_.graze_back_off / settings_.search_speed) next(Phase::turn);
        return Status::running;
      case Phase::turn: {
        const double error = wrap_angle(target_heading_ - io.heading());
        io.steer(4.0 * error);
        if (std::abs(error) < radians(3.0)) next(Phase::approach);
        return Status::running;
      }
      case Phase::approach: {
        if (io.bumper().mode != 0) {
          next(Phase::face);
          return Status::running;
        }
        const double toward_face = wrap_angle(face_heading_ - io.heading());
        if (phase_time_ > 0.3 && io.sonar(toward_face) > settings_.graze_miss_range) return Status::failure;
        const double error = wrap_angle(target_heading_ - io.heading());
        io.steer(4.0 * error);
        io.drive(settings_.search_speed);
        return Status::running;
      }
      case Phase::face: {
        const int mode = io.bumper().mode;
        if (mode == 0) return Status::success;  // push-track's end-of-face? takes over
        if ((mode >= 7 && mode <= 9) || phase_time_ > 1.0) return Status::success;
        io.steer(settings_.align_gain * bumper_mode_angle(mode));
        return Status::running;
      }
    }
    return Status::failure;
  }

 private:
  enum class Phase { back_off, turn, approach, face };
  void next(Phase phase) {
    phase_ = phase;
    phase_time_ = 0.0;
  }
  BehaviourSettings settings_;
  Period period_;
  Phase phase_ = Phase::back_off;
  double phase_time_ = 0.0;
  double side_ = 1.0;
  double face_heading_ = 0.0;
  double target_heading_ = 0.0;
};

// Dead reckoning to a planner's goal pose: turn toward it, drive, then turn to its heading.
class Goto : public Behaviour {
 public:
  Goto(const BehaviourSettings& settings, std::string label) : settings_(settings), label_(std::move(label)) {}
  Status tick(AgentIo& io) override {
    const auto goal = io.goal(label_);
    if (!goal) return Status::failure;
    const Pose2 pose = io.odometry_pose();
    const Vec2 to_goal{goal->x - pose.x, goal->y - pose.y};
    const double distance = norm(to_goal);
    if (distance > settings_.goto_tolerance) {
      const double error = wrap_angle(std::atan2(to_goal.y, to_goal.x) - pose.theta);
      io.steer(4.0 * error);
      if (std::abs(error) < radians(10.0)) io.drive(std::min(settings_.search_speed, 2.0 * distance + 0.02));
      return Status::running;
    }
    const double error = wrap_angle(goal->theta - pose.theta);
    if (std::abs(error) < radians(1.0)) return Status::success;
    io.steer(4.0 * error);
    return Status::running;
  }

 private:
  BehaviourSettings settings_;
  std::string label_;
};

class Wait : public Behaviour {
 public:
  Status tick(AgentIo&) override { return Status::running; }
};

}  // namespace

std::unique_ptr<Behaviour> make_prim_push(const BehaviourSettings& s) { return std::make_unique<PrimPush>(s); }
std::unique_ptr<Behaviour> make_align(const BehaviourSettings& s) { return std::make_unique<Align>(s); }
std::unique_ptr<Behaviour> make_push_track(const BehaviourSettings& s) { return std::make_unique<PushTrack>(s); }
std::unique_ptr<Behaviour> make_steer(const BehaviourSettings& settings) { return std::make_unique<Steer>(settings); }
std::unique_ptr<Behaviour> make_guarded_move(const BehaviourSettings& s) { return std::make_unique<GuardedMove>(s); }
std::unique_ptr<Behaviour> make_spin(const BehaviourSettings& s) { return std::make_unique<Spin>(s); }
std::unique_ptr<Behaviour> make_graze(const BehaviourSettings& s) { return std::make_unique<Graze>(s); }
std::unique_ptr<Behaviour> make_goto(const BehaviourSettings& s, const std::string& label) {
  return std::make_unique<Goto>(s, label);
}
std::unique_ptr<Behaviour> make_wait() { return std::make_unique<Wait>(); }

}  // namespace iinv::sim
