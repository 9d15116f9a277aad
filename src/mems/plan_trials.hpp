#pragma once
/// A plan run on the discrete actuator array from random starts (`iinv mems simulate`, docs/mems.md): where
/// each run ends, how far the final orientations spread, and the largest error of the array's wrench
/// against the continuous field's (for array_error_bound).
#include <cstdint>
#include <vector>

#include "mems/actuator_array.hpp"
#include "mems/planner.hpp"

namespace iinv::mems {

struct PlanTrial {
  std::vector<Pose> poses;   ///< the start, then the pose after each squeeze
  double final_angle = 0.0;  ///< the last pose's orientation modulo the plan's period, in [0, period)
  bool settled = true;       ///< every squeeze came to rest within MotionSettings::max_steps
};

struct PlanTrials {
  std::vector<PlanTrial> trials;
  double spread = 0.0;  ///< the largest distance (modulo the period) of a final orientation from the first's
  int unsettled = 0;    ///< runs with a squeeze not at rest by the time limit
  double largest_moment_error = 0.0;  ///< [N m] |M_array - M_continuous| over every step of every run
  double largest_force_error = 0.0;   ///< [N]
};

/// `trials` runs of `plan.line_angles` from the array's centre at orientations drawn uniformly from `seed`.
PlanTrials run_plan_trials(const ArrayGeometry& array, const Polygon& part, const Plan& plan, std::uint64_t seed,
                           int trials);

}  // namespace iinv::mems
