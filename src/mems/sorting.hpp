#pragma once
/// The array as a sensorless geometric filter: find a squeeze program after which a fixed gate separates the
/// parts. The gate is a slot parallel to the last squeeze line: a part passes when its width across the line is
/// below the slot's width. A program separates the parts when, over every orientation each part can be in after
/// it, their widths fall in disjoint intervals at least `gate_tolerance` apart (then slots at the gaps' midpoints
/// sort them).
///
/// Two searches. The exact one (the default) uses that a program's outcome, which stable angle each part can be in
/// after each squeeze, changes only where the next line angle makes a probe (a possible orientation +-slack) cross an
/// unstable angle of that part: between two such critical angles every line angle gives the same outcome, and at a
/// critical angle itself the outcome is the one just above it (basins are half-open, probes grow with the angle). So
/// one angle per interval between critical angles tries every distinct outcome, and since a part at rest sits at a
/// stable angle relative to the last line, its widths depend on the outcome alone. Outcomes are deduplicated (the
/// state is each part's set of basins, relative to the last line), breadth first, so the shortest program is found
/// and, among the shortest, the one with the widest gap between intervals. The grid search (the old method, kept as
/// the baseline) tries later squeezes only on `angle_steps` angles in [0, pi).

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
  std::size_t programs_tried = 0;       ///< (state, line angle) pairs evaluated
  double separation = 0.0;              ///< smallest gap between consecutive intervals of the program found (m)
  bool exhaustive = true;               ///< false when the exact search hit its state budget before the bound
  std::string reason;
};

/// Exact search over programs of 1..length_bound squeezes (first at angle 0: the start is unknown, so any first angle
/// is as good), shortest first, then widest gap. `length_bound` 0 uses the largest plan-length bound of the parts,
/// capped at 4. At most `state_budget` distinct outcomes are kept per length (then `exhaustive` is false).
SortingResult find_sorting_program(const std::vector<std::pair<std::string, Polygon>>& parts, double gate_tolerance,
                                   std::size_t length_bound = 0, double slack = 1e-3,
                                   std::size_t state_budget = 200000);

/// The baseline: later squeezes on a grid of `angle_steps` angles in [0, pi), first program found.
SortingResult find_sorting_program_grid(const std::vector<std::pair<std::string, Polygon>>& parts,
                                        double gate_tolerance, std::size_t length_bound = 0, int angle_steps = 36,
                                        double slack = 1e-3);

}  // namespace iinv::mems
