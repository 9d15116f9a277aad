#pragma once
/// Sensorless orienting plans (Goldberg 1993, "Orienting polygonal parts without sensing"), by back-chaining on
/// the squeeze function: W_1 is the widest basin; W_{k+1} the widest union of consecutive basins whose stable
/// angles span less than W_k. Every width is reduced by 2 * slack, so each squeeze tolerates an angle error of
/// `slack` on either side. The first squeeze (any angle) leaves the stable angles, spanning period - widest gap;
/// the plan needs K more squeezes where K is the first level with W_K above that span.
///
/// Angles: `line_angles` are world directions of the squeeze line (or the jaws), in [0, pi). A part at world
/// orientation phi sees the line at theta = alpha - phi in its frame; after the squeeze theta is s(theta).
/// Orientations are unique up to the symmetry period (for a squeeze device at least up to pi: the field cannot
/// tell a part from its 180-degree rotation).

#include <optional>
#include <string>
#include <vector>

#include "equilibria.hpp"

namespace iinv::mems {

/// The outcome of planning.
struct Plan {
  bool exists = false;
  std::vector<double> line_angles;  ///< world squeeze angles, first to last (rad, [0, pi))
  double final_orientation = 0.0;   ///< the part's world orientation afterwards, modulo `period`
  double period = 0.0;
  std::size_t stable_count = 0;  ///< stable angles per period
  std::size_t length_bound = 0;  ///< stable_count^2 + 1: each back-chaining level adds a new basin pair
  /// stable_count: the linear bound on plan length Goldberg conjectured, for zero slack and squeeze functions in
  /// general position. Proven here for up to two stable angles, checked (never exceeded) on generated parts and
  /// random squeeze functions, not proven in general; an exact tie or slack can exceed it (docs/mems.md, "Plan
  /// length").
  std::size_t linear_bound = 0;
  double slack = 0.0;
  std::string reason;  ///< why no plan exists
  std::size_t length() const { return line_angles.size(); }
};

/// Plans for the squeeze function `function`; slack in radians (default 1e-3 of a period).
Plan plan_orientation(const SqueezeFunction& function, std::optional<double> slack = std::nullopt);

/// Plans for `part` under `device` (analyse + plan_orientation); reports degenerate potentials as "no plan".
Plan plan_orientation(const Polygon& part, Device device, std::optional<double> slack = std::nullopt);

/// Result of checking a plan by brute force.
struct PlanCheck {
  bool all_agree = false;
  std::size_t starts = 0;
  double largest_spread = 0.0;  ///< largest angular distance (mod period) between final orientations
  std::vector<double> finals;   ///< final world orientation per start, modulo the period
};

/// Runs the plan from `starts` evenly spaced plus `starts` seeded random world orientations by integrating the
/// rotation d(phi)/dt = U'(alpha - phi) for each squeeze (independent of the basin table), and checks that every
/// run ends at the same orientation modulo `period` within `tolerance` rad.
PlanCheck verify_plan_brute_force(const OrientationModel& model, const std::vector<double>& line_angles, double period,
                                  std::size_t starts, std::uint64_t seed, double tolerance = 1e-6);

/// The world orientation after one squeeze at line angle alpha, by integrating the rotation (see above).
double integrate_squeeze(const OrientationModel& model, double alpha, double phi);

}  // namespace iinv::mems
