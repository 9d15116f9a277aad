#pragma once
// The quasi-static limit surface of a uniformly loaded rectangle, integrated on a fine grid: the independent
// second method the floor-friction tests compare the simulator with.
#include <cmath>

namespace iinv::sim::test_support {

// For rotation about the centre of rotation (-c, 0) of a width x length rectangle centred at the origin,
// the ratio of the friction moment to the friction force (midpoint rule on grid x grid cells).
inline double moment_arm_for_rotation_centre(double width, double length, double c, int grid) {
  double force_y = 0.0, moment = 0.0;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const double x = (-0.5 + (i + 0.5) / grid) * width;
      const double y = (-0.5 + (j + 0.5) / grid) * length;
      // velocity of (x, y) for unit counter-clockwise rotation about (-c, 0): (-y, x + c)
      const double vx = -y, vy = x + c, speed = std::hypot(vx, vy);
      const double fx = -vx / speed, fy = -vy / speed;
      force_y += fy;
      moment += x * fy - y * fx;
    }
  return moment / force_y;
}

// A frictionless point push along +y at (d, -length/2): the box turns about (-c, 0) where the limit
// surface's moment arm equals d, so the pushed point moves at omega (d + c) and the heading changes by
// 1 / (d + c) rad per metre of push. c by bisection (the arm falls from large, pure rotation, to 0, pure
// translation, as c grows).
inline double heading_rate_of_offset_push(double width, double length, double d, int grid = 400, int halvings = 100) {
  double low = 1e-4, high = 100.0;
  for (int i = 0; i < halvings; ++i) {
    const double mid = std::sqrt(low * high);
    if (moment_arm_for_rotation_centre(width, length, mid, grid) > d) low = mid;
    else high = mid;
  }
  return 1.0 / (d + std::sqrt(low * high));
}

}  // namespace iinv::sim::test_support
