#pragma once
/// The angular error the discrete actuator array introduces into the squeeze field's stable orientations, used as
/// the planner's slack on the array (derivation in docs/mems.md, "Slack on the array").

#include "actuator_array.hpp"
#include "equilibria.hpp"

namespace iinv::mems {

/// The pieces of the estimate, so that reports can show where the number comes from.
struct ArrayAngleError {
  double moment_error = 0.0;   ///< 3-sigma moment discrepancy per unit force density (m^3)
  double stiffness = 0.0;      ///< smallest U'' over the stable angles (m^3 / rad)
  double angle = 0.0;          ///< moment_error / stiffness (rad): the slack to plan with
  double outline_cells = 0.0;  ///< cells the outline crosses
  double line_cells = 0.0;     ///< cells the squeeze line crosses under the part
};

/// The estimate for `part` (whose squeeze-field analysis is `analysis`) on `array`; angle is +inf when some stable
/// angle is degenerate (U'' = 0).
ArrayAngleError array_angle_error(const ArrayGeometry& array, const Polygon& part, const DeviceAnalysis& analysis);

}  // namespace iinv::mems
