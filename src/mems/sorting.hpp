#pragma once
/// The array as a sensorless geometric filter: find a squeeze program after which a fixed gate separates the
/// parts. The gate is a slot parallel to the last squeeze line: a part passes when its width across the line is
/// below the slot's width. A program separates the parts when, over every orientation each part can be in after
/// it, their widths fall in disjoint intervals at least `gate_tolerance` apart (then slots at the gaps' midpoints
/// sort them).

#include <optional>
#include <string>
#include <vector>

#include "equilibria.hpp"

namespace iinv::mems {

/// One part's interval of widths across the last line.
struct GateInterval {
  std::string part;
  double narrowest = 0.0;
  double widest = 0.0;
};

/// The search's outcome.
struct SortingResult {
  bool found = false;
  std::vector<double> line_angles;      ///< world squeeze angles of the program
  std::vector<GateInterval> intervals;  ///< per part, sorted by width
  std::vector<double> gate_widths;      ///< slot widths separating consecutive parts
  std::size_t length_bound = 0;         ///< programs up to this length were searched
  std::size_t programs_tried = 0;
  std::string reason;
};

/// Searches programs of 1..length_bound squeezes (first at angle 0, later ones on a grid of `angle_steps` angles in
/// [0, pi)), shortest first. `length_bound` 0 uses the largest plan-length bound of the parts, capped at 4.
SortingResult find_sorting_program(const std::vector<std::pair<std::string, Polygon>>& parts, double gate_tolerance,
                                   std::size_t length_bound = 0, int angle_steps = 36, double slack = 1e-3);

}  // namespace iinv::mems
