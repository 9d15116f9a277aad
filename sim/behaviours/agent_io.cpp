#include "sim/behaviours/agent_io.hpp"

namespace iinv::sim {

AgentIo::AgentIo(std::string agent_name, PlanarWorld& world, RobotId robot, Channel& channel,
                 std::uint64_t seed, OdometrySpec odometry_spec, SonarSpec sonar_spec)
    : name_(std::move(agent_name)),
      world_(world),
      robot_(robot),
      channel_(channel),
      random_(seed),
      odometry_(world, robot, world.robot_pose(robot), odometry_spec),
      sonar_spec_(sonar_spec) {}

BumperReading AgentIo::bumper() {
  used_.insert(used::bumper);
  if (!bumper_cache_) bumper_cache_ = read_bumper(world_, robot_);
  return *bumper_cache_;
}

double AgentIo::sonar(double relative_angle) {
  used_.insert(used::sonar);
  return sonar_range(world_, robot_, relative_angle, sonar_spec_, random_);
}

Pose2 AgentIo::odometry_pose() {
  used_.insert(used::odometry);
  return odometry_.estimate();
}

double AgentIo::odometry_distance() {
  used_.insert(used::odometry);
  return odometry_.distance();
}

double AgentIo::clock() {
  used_.insert(used::clock);
  return world_.time();
}

double AgentIo::wheel_speed() {
  used_.insert(used::translate_motor);
  return world_.robot_wheel_speed(robot_);
}

double AgentIo::heading() {
  used_.insert(used::rotate_motor);
  return world_.robot_pose(robot_).theta;
}

void AgentIo::drive(double speed) {
  used_.insert(used::translate_motor);
  drive_commanded_ = true;
  commanded_speed_ = speed;
  world_.wheels(robot_).drive(speed);
}

void AgentIo::steer(double rate) {
  used_.insert(used::rotate_motor);
  steer_commanded_ = true;
  world_.wheels(robot_).steer(rate);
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
  used_.insert(used::geometric_model);
  return it->second;
}

void AgentIo::send(const std::string& to, const std::string& label, std::uint64_t bits) {
  channel_.send({name_, to, label, bits, world_.time()});
}

bool AgentIo::receive(const std::string& label) { return channel_.receive(name_, label); }

void AgentIo::begin_tick() {
  drive_commanded_ = false;
  steer_commanded_ = false;
  bumper_cache_.reset();
}

void AgentIo::end_tick() {
  // Motors nobody commanded this tick are unpowered: the drive back-drivable, the steering compliant
  // (which is what lets a flat bumper align its robot passively).
  if (!drive_commanded_) {
    world_.wheels(robot_).drive_off();
    commanded_speed_ = 0.0;
  }
  drive_in_effect_ = drive_commanded_;
  if (!steer_commanded_) world_.wheels(robot_).steer_off();
}

void AgentIo::after_world_step() { odometry_.update(world_, random_); }

}  // namespace iinv::sim
