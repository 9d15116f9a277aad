#pragma once
/// Dead-reckoning odometry of a synchro-drive base: integrates the drive encoder (distance along the
/// heading) and the steering encoder (heading change), each with seeded multiplicative noise per step.
#include "sim/physics/planar_world.hpp"
#include "sim/physics/random.hpp"

namespace iinv::sim {

struct OdometrySpec {
  double distance_noise = 0.01;  ///< relative standard deviation of each step's travelled distance
  double heading_noise = 0.01;   ///< relative standard deviation of each step's heading change
};

class Odometry {
 public:
  Odometry(const PlanarWorld& world, RobotId robot, Pose2 initial_estimate, OdometrySpec spec);
  /// Call once per world step, after it.
  void update(const PlanarWorld& world, Random& random);
  Pose2 estimate() const { return estimate_; }
  /// Signed distance travelled along the heading since the start [m].
  double distance() const { return distance_; }

 private:
  RobotId robot_;
  OdometrySpec spec_;
  Pose2 estimate_;
  double last_true_heading_;
  double distance_ = 0.0;
};

}  // namespace iinv::sim
