#include "sim/sensors/odometry.hpp"

#include <cmath>

namespace iinv::sim {

Odometry::Odometry(const PlanarWorld& world, RobotId robot, Pose2 initial_estimate, OdometrySpec spec)
    : robot_(robot), spec_(spec), estimate_(initial_estimate), last_true_heading_(world.robot_pose(robot).theta) {}

void Odometry::update(const PlanarWorld& world, Random& random) {
  const double step_distance = world.robot_wheel_speed(robot_) * world.time_step();
  const double true_heading = world.robot_pose(robot_).theta;
  const double step_turn = wrap_angle(true_heading - last_true_heading_);
  last_true_heading_ = true_heading;
  const double measured_distance = step_distance * (1.0 + random.normal(0.0, spec_.distance_noise));
  const double measured_turn = step_turn * (1.0 + random.normal(0.0, spec_.heading_noise));
  estimate_.theta = wrap_angle(estimate_.theta + measured_turn);
  estimate_.x += measured_distance * std::cos(estimate_.theta);
  estimate_.y += measured_distance * std::sin(estimate_.theta);
  distance_ += measured_distance;
}

}  // namespace iinv::sim
