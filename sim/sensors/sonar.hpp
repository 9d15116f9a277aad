#pragma once
/// Sonar: a Bullet ray test from the robot's rim outward at `relative_angle` from its heading, at mid
/// height, with seeded Gaussian range noise; `max_range` when nothing is hit.
#include "sim/physics/planar_world.hpp"
#include "sim/physics/random.hpp"

namespace iinv::sim {

struct SonarSpec {
  double max_range = 3.0;     ///< [m]
  double noise_sigma = 0.01;  ///< [m] range noise, standard deviation
};

double sonar_range(const PlanarWorld& world, RobotId robot, double relative_angle, const SonarSpec& spec,
                   Random& random);

}  // namespace iinv::sim
