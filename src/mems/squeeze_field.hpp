#pragma once
/// The continuous squeeze field (docs/mems.md, "Model and units"): every point of the part is pushed perpendicularly
/// toward a line l. Angles are the direction of l in the part's own frame, radians; lengths in metres.
///
/// With d = (cos theta, sin theta) along l and n = (-sin theta, cos theta) across it, the part below l
/// (n.p < c) is pushed along +n and the part above along -n, each with a force proportional to its area.
/// The potential U(theta) = integral over the part of |n.p - c| dA with c the area-bisecting offset; its
/// derivative equals the moment, dU/dtheta = (A/2) d.(c_below - c_above) (envelope theorem), and the
/// part turns so that U decreases: minima of U are the stable equilibria.

#include "polygon.hpp"

namespace iinv::mems {

/// Everything the field does to a part at one line angle, for the area-bisecting line.
struct SqueezeState {
  double theta = 0.0;       ///< line direction in the part frame (rad)
  double offset = 0.0;      ///< c: the line is {p : n.p = c}, part frame, metres
  double area_below = 0.0;  ///< area with n.p < c (m^2)
  double area_above = 0.0;
  Point centroid_below = Point::Zero();
  Point centroid_above = Point::Zero();
  double moment = 0.0;     ///< dU/dtheta = (A/2) d.(c_below - c_above)  (m^3, per unit force density)
  double potential = 0.0;  ///< U = integral |n.p - c| dA  (m^3)
};

/// The offset c of the line with direction theta that bisects the part's area (exact, by a sweep over the
/// vertices: the chord length is piecewise linear in c, so the area below is piecewise quadratic).
double bisecting_offset(const Polygon& part, double theta);

/// The full state of the squeeze field at line angle theta.
SqueezeState squeeze_state(const Polygon& part, double theta);

/// The same for the part's unit copy (Polygon::unit_vertices): lengths in radii, the centroid at the origin.
SqueezeState unit_squeeze_state(const Polygon& part, double theta);

/// Net force (per unit force density, m^2) on the part from a squeeze line at angle theta and offset c that need
/// not bisect: (area_below - area_above) n. Zero exactly when the line bisects the area.
Point squeeze_force(const Polygon& part, double theta, double offset);

}  // namespace iinv::mems
