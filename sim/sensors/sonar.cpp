#include "sim/sensors/sonar.hpp"

#include <algorithm>
#include <cmath>

namespace iinv::sim {

double sonar_range(const PlanarWorld& world, RobotId robot, double relative_angle, const SonarSpec& spec,
                   Random& random) {
  const Pose2 pose = world.robot_pose(robot);
  const RobotSpec& robot_spec = world.robot_spec(robot);
  const double angle = pose.theta + relative_angle;
  const double z = robot_spec.height / 2.0;
  const double start_distance = robot_spec.radius + 0.005;
  const btVector3 from(pose.x + start_distance * std::cos(angle), pose.y + start_distance * std::sin(angle), z);
  const btVector3 to(pose.x + (start_distance + spec.max_range) * std::cos(angle),
                     pose.y + (start_distance + spec.max_range) * std::sin(angle), z);
  btCollisionWorld::ClosestRayResultCallback callback(from, to);
  world.bullet().rayTest(from, to, callback);
  const double noise = random.normal(0.0, spec.noise_sigma);  // drawn always, so the stream is hit-independent
  if (!callback.hasHit()) return spec.max_range;
  return std::clamp(callback.m_closestHitFraction * spec.max_range + noise, 0.0, spec.max_range);
}

}  // namespace iinv::sim
