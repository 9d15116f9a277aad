#pragma once
/// Goldberg's frictionless parallel-jaw gripper: the part turns until the distance between the jaws (the
/// diameter, or width, function of its convex hull) is locally minimal. Angles are the jaws' direction in the
/// part frame (radians), as for the squeeze line, so both devices share one planner.

#include "polygon.hpp"

namespace iinv::mems {

/// Width of the convex hull `hull` across jaws parallel to direction theta: max n.v - min n.v, n the jaws' normal.
double diameter(const std::vector<Point>& hull, double theta);

/// Right derivative of `diameter` in theta (the function has kinks at its minima, where a jaw is flush with an edge).
double diameter_slope(const std::vector<Point>& hull, double theta);

}  // namespace iinv::mems
