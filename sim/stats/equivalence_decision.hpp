#pragma once
/// The verdict of `A ~ B by simulation` (docs/simulator.md, "Equivalence verdicts"): the success rates
/// compared within a margin and the final configurations by the robust Hausdorff interval; no verdict
/// below the fewest trials that give the success-rate test its power, and an estimate of the trials
/// needed when the data do not decide.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/stats/equivalence.hpp"

namespace iinv::sim {

struct EquivalenceDesign {
  double epsilon = 0.1745;       ///< configuration margin (rad for theta, m for pose)
  double success_margin = 0.25;  ///< success-rate margin (a difference of proportions)
  double confidence = 0.95;      ///< overall, for the whole sequence of looks
  int looks = 1;                 ///< planned looks of a sequential run (1: a fixed number of trials)
  double power = 0.8;
  double design_success = 0.9;  ///< the success rate at which the power is computed
  int bootstrap_resamples = 1000;
  int permutations = 999;
  std::uint64_t seed = 1;
  /// Each look's two-sided confidence: Bonferroni over the planned looks.
  double look_confidence() const { return 1.0 - (1.0 - confidence) / looks; }
};

/// One side's trials: every final configuration (goal reached or not) and how many reached the goal.
struct SideOutcomes {
  std::vector<Configuration> configurations;
  std::uint64_t successes = 0;
};

struct EquivalenceResult {
  std::uint64_t trials = 0;          ///< per side (the smaller side)
  std::uint64_t minimum_trials = 0;  ///< below it no verdict (power at the design point)
  double statistic = 0.0;            ///< robust Hausdorff of the final configurations
  Interval interval;                 ///< its bootstrap interval at the look's confidence
  Verdict configuration_verdict = Verdict::inconclusive;
  Interval success_difference;  ///< p_a - p_b, Newcombe's interval at the look's confidence
  Verdict success_verdict = Verdict::inconclusive;
  PermutationTest energy;  ///< reported beside the verdict, not part of it
  Verdict verdict = Verdict::inconclusive;
  std::uint64_t trials_needed = 0;  ///< an inconclusive verdict: the estimated trials per side that decide it
  std::string reason;               ///< an inconclusive verdict: why, for people
};

/// The minimum trials per side for `design` at its look confidence.
std::uint64_t minimum_trials(const EquivalenceDesign& design);

EquivalenceResult decide_equivalence(const SideOutcomes& a, const SideOutcomes& b, const Metric& metric,
                                     const EquivalenceDesign& design);

}  // namespace iinv::sim
