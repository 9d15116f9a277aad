#include "mems/plan_trials.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace iinv::mems {

PlanTrials run_plan_trials(const ArrayGeometry& array, const Polygon& part, const Plan& plan, std::uint64_t seed,
                           int trials) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  MotionSettings motion;
  motion.measure_error = true;
  PlanTrials out;
  for (int trial = 0; trial < trials; ++trial) {
    PlanTrial run;
    Pose pose{array.centre(), angle(generator)};
    run.poses.push_back(pose);
    for (double alpha : plan.line_angles) {
      const ArrayRun squeeze = simulate_squeeze(array, part, pose, {alpha, 0.0}, motion);
      run.settled = run.settled && squeeze.settled;
      out.largest_moment_error = std::max(out.largest_moment_error, squeeze.largest_moment_error);
      out.largest_force_error = std::max(out.largest_force_error, squeeze.largest_force_error);
      pose = squeeze.final_pose;
      run.poses.push_back(pose);
    }
    if (!run.settled) ++out.unsettled;
    run.final_angle = std::fmod(pose.angle, plan.period);
    if (run.final_angle < 0) run.final_angle += plan.period;
    out.trials.push_back(run);
  }
  for (const PlanTrial& run : out.trials) {
    const double gap = std::fmod(std::abs(run.final_angle - out.trials.front().final_angle), plan.period);
    out.spread = std::max(out.spread, std::min(gap, plan.period - gap));
  }
  return out;
}

}  // namespace iinv::mems
