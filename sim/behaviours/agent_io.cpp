#include "sim/behaviours/agent_io.hpp"

#include <cmath>
#include <limits>

namespace iinv::sim {

AgentIo::AgentIo(std::string agent_name, PlanarWorld& world, RobotId robot, Channel& channel, std::uint64_t seed,
                 OdometrySpec odometry_spec, SonarSpec sonar_spec)
    : name_(std::move(agent_name)),
      world_(world),
      robot_(robot),
      channel_(channel),
      random_(seed),
      odometry_(std::in_place, world, robot, world.robot_pose(robot), odometry_spec),
      sonar_spec_(sonar_spec),
      previous_heading_(world.robot_pose(robot).theta) {}

AgentIo::AgentIo(std::string agent_name, PlanarWorld& world, Channel& channel, std::uint64_t seed)
    : name_(std::move(agent_name)), world_(world), channel_(channel), random_(seed) {}

BumperReading AgentIo::bumper() {
  used_.insert(used::bumper);
  if (!robot_) return {};
  if (!bumper_cache_) bumper_cache_ = read_bumper(world_, *robot_);
  return *bumper_cache_;
}

double AgentIo::sonar(double relative_angle) {
  used_.insert(used::sonar);
  if (!robot_) return sonar_spec_.max_range;
  return sonar_range(world_, *robot_, relative_angle, sonar_spec_, random_);
}

Pose2 AgentIo::odometry_pose() {
  used_.insert(used::odometry);
  return odometry_ ? odometry_->estimate() : Pose2{};
}

double AgentIo::odometry_distance() {
  used_.insert(used::odometry);
  return odometry_ ? odometry_->distance() : 0.0;
}

double AgentIo::clock() {
  used_.insert(used::clock);
  return world_.time();
}

double AgentIo::wheel_speed() {
  used_.insert(used::translate_motor);
  return robot_ ? world_.robot_wheel_speed(*robot_) : 0.0;
}

double AgentIo::heading() {
  used_.insert(used::rotate_motor);
  return robot_ ? world_.robot_pose(*robot_).theta : 0.0;
}

double AgentIo::time_since_contact() {
  used_.insert(used::bumper);
  if (!had_contact_) return std::numeric_limits<double>::infinity();
  return world_.time() - last_contact_time_;
}

int AgentIo::last_contact_mode() {
  used_.insert(used::bumper);
  return last_contact_mode_;
}

double AgentIo::turn_to_last_contact() {
  used_.insert(used::bumper);
  used_.insert(used::rotate_motor);
  return had_contact_ ? last_contact_bearing_ - unwrapped_heading_ : 0.0;
}

double AgentIo::turn_during_contact() {
  used_.insert(used::bumper);
  used_.insert(used::rotate_motor);
  return contact_turn_;
}

double AgentIo::contact_slip_speed() {
  used_.insert(used::slip_sensor);
  return slip_speed_;
}

double AgentIo::free_drive_time() {
  used_.insert(used::force_sensor);
  return free_drive_time_;
}

double AgentIo::time_at_force_limit() {
  used_.insert(used::force_sensor);
  return stall_time_;
}

void AgentIo::drive(double speed) {
  used_.insert(used::translate_motor);
  if (!robot_ || halted_) return;
  drive_commanded_ = true;
  commanded_speed_ = speed;
  world_.wheels(*robot_).drive(speed);
}

void AgentIo::steer(double rate) {
  used_.insert(used::rotate_motor);
  if (!robot_ || halted_) return;
  steer_commanded_ = true;
  world_.wheels(*robot_).steer(rate);
}

void AgentIo::hold_heading() { steer(0.0); }

const PathInfo* AgentIo::path() {
  if (!path_) return nullptr;
  used_.insert(used::path_info);
  return &*path_;
}

std::optional<Pose2> AgentIo::goal(const std::string& label) {
  auto it = goals_.find(label);
  if (it == goals_.end()) return std::nullopt;
  // The planner's output is stored on the robot as its part of the schedule.
  used_.insert(used::schedule);
  return it->second;
}

const PushSchedule* AgentIo::schedule() {
  if (!schedule_) return nullptr;
  used_.insert(used::schedule);
  return &*schedule_;
}

bool AgentIo::send(const std::string& to, const std::string& label, std::uint64_t bits, std::uint64_t value) {
  used_.insert(used::radio);
  const double now = world_.time();
  auto it = last_sent_.find(to);
  if (it != last_sent_.end() && now - it->second < round_ - 1e-12) return false;
  last_sent_[to] = now;
  last_send_time_ = now;
  answering_.erase(label);
  channel_.send({name_, to, label, bits, now, value});
  return true;
}

bool AgentIo::receive(const std::string& label) { return receive_message(label).has_value(); }

std::optional<Message> AgentIo::receive_message(const std::string& label) {
  used_.insert(used::radio);
  Message message;
  if (!channel_.receive(name_, label, &message)) return std::nullopt;
  answering_.insert(message.label);
  return message;
}

void AgentIo::begin_tick() {
  drive_commanded_ = false;
  steer_commanded_ = false;
  // The bumper reading cached by after_world_step is still current: nothing moved since.
}

void AgentIo::end_tick() {
  if (!robot_) return;
  // Motors nobody commanded this tick are unpowered: the drive back-drivable, the steering compliant
  // (which is what lets a flat bumper align its robot passively).
  if (!drive_commanded_) {
    world_.wheels(*robot_).drive_off();
    commanded_speed_ = 0.0;
  }
  drive_in_effect_ = drive_commanded_;
  if (!steer_commanded_) world_.wheels(*robot_).steer_off();
}

void AgentIo::after_world_step() {
  if (!robot_) return;
  odometry_->update(world_, random_);
  // The sensor circuits below run on the robot every step (a debounce, a stall timer); reading them
  // through the accessors is what records the resource.
  const BumperReading reading = read_bumper(world_, *robot_);
  bumper_cache_ = reading;
  const double heading = world_.robot_pose(*robot_).theta;
  unwrapped_heading_ += wrap_angle(heading - previous_heading_);
  previous_heading_ = heading;
  if (reading.mode != 0) {
    // A new episode starts after a break as long as end-of-face?'s debounce (0.1 s).
    if (!had_contact_ || world_.time() - last_contact_time_ > 0.1) contact_onset_heading_ = unwrapped_heading_;
    contact_turn_ = unwrapped_heading_ - contact_onset_heading_;
    had_contact_ = true;
    last_contact_mode_ = reading.mode;
    last_contact_bearing_ = unwrapped_heading_ + bumper_mode_angle(reading.mode);
    last_contact_time_ = world_.time();
  }
  // The slip sensor holds its peak for slip_hold_time: a pusher's align phases (drive unpowered for up to a
  // control period) pause the object briefly, and a reading of that pause is not the jam that ends a step.
  const double slip_now = reading.mode != 0 ? reading.contact_slip_speed : 0.0;
  if (slip_now >= slip_speed_ || world_.time() - slip_peak_time_ > slip_hold_time) {
    slip_speed_ = slip_now;
    slip_peak_time_ = world_.time();
  }
  const double wheel = world_.robot_wheel_speed(*robot_);
  const bool stalled =
      drive_in_effect_ && std::abs(commanded_speed_) > 0.0 && std::abs(wheel) < 0.2 * std::abs(commanded_speed_);
  // A step without drive command neither counts nor clears the timer: push-track alternates prim-push
  // (0.2 s) with align (drive unpowered), and a timer cleared by every align phase never reached
  // blocked?'s 0.3 s, so a robot pushing a jammed object never passed the token.
  // A gap longer than an align phase clears it: a robot that stood still since its last stall (a
  // stationary robot waiting for the token) has not pushed, and a timer kept from its last turn answered
  // blocked? before it drove at all, so the token circled without anyone pushing.
  if (drive_in_effect_) {
    stall_time_ = stalled ? stall_time_ + world_.time_step() : 0.0;
    if (!stalled) free_drive_time_ += world_.time_step();
    last_drive_time_ = world_.time();
  } else if (world_.time() - last_drive_time_ > stall_hold_time + 1e-9) {
    stall_time_ = 0.0;
    free_drive_time_ = 0.0;
  }
}

}  // namespace iinv::sim
