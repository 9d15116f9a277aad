#include "scenario/scenario.hpp"

namespace iinv::sim {

const std::vector<ScenarioKeyInfo>& scenario_keys() {
  static const std::vector<ScenarioKeyInfo> keys{
      {"object-length", "m", "0.05 .. 2", "the object's extent along its x axis (the long faces' length)"},
      {"object-width", "m", "0.05 .. 2", "the object's extent along its y axis"},
      {"object-mass", "kg", "0.1 .. 10", "the object's mass"},
      {"symmetry", "", "1 .. 8", "rotational symmetry order; theta is compared modulo 2 pi / symmetry"},
      {"floor-friction", "", "0.05 .. 1.5, number or range", "object-floor Coulomb coefficient, uniform per trial"},
      {"contact-friction", "", "0 .. 1.5, number or range", "object-bumper coefficient, uniform per trial"},
      {"placement-noise", "m", "0 .. 0.3", "uniform +- on each robot's start position"},
      {"heading-noise", "rad", "0 .. 0.8", "uniform +- on each robot's start heading"},
      {"orientation-noise", "rad", "0 .. 0.8", "uniform +- on the object's start orientation"},
      {"sonar-noise", "m", "0 .. 0.1", "sonar range noise (standard deviation)"},
      {"odometry-noise", "", "0 .. 0.2", "odometry's relative noise per step (distance and heading)"},
      {"backdrive-force", "N", "0 .. 25", "force that back-drives an unpowered drive train"},
      {"traction", "name", "ideal | coulomb", "wheels: never slip (the paper's model), or Coulomb traction"},
      {"wheel-friction", "", "0.05 .. 1.5", "tyre-floor Coulomb coefficient (coulomb traction)"},
      {"robot-mass", "kg", "0.5 .. 100", "each robot's mass: inertia and, with coulomb traction, grip"},
      {"drive-force", "N", "1 .. 500", "the drive's stall force at the wheels"},
      {"drive-free-speed", "m/s (plain number)", "0 .. 10", "the drive's no-load speed; 0: no speed limit"},
      {"cornering-stiffness", "1/rad (plain number)", "0 .. 50",
       "tyres' cornering stiffness per unit normal load (coulomb traction); 0: no slip angle"},
      {"tyre-relaxation-length", "m", "0.005 .. 0.5",
       "rolling distance over which the slip angle follows the side force"},
      {"stray-tolerance", "m", "0.01 .. 2", "Pusher/Steerer: off the commanded circle by more is lost"},
      {"slip-limit", "m", "0.001 .. 1", "Pusher/Steerer: the Steerer's total side-slip that loses control"},
      {"goal", "rad", "-2 pi .. 2 pi", "the rotation to achieve, counter-clockwise"},
      {"goal-for", "name rad", "-2 pi .. 2 pi", "`goal-for PROTOCOL ANGLE`: that protocol's own goal"},
      {"goal-tolerance", "rad", "0.001 .. 0.8", "the experimenter stops the robots within this of the goal"},
      {"trials", "", "1 .. 100000", "seeded trials per protocol"},
      {"seed", "", ">= 0", "base seed; trial i uses trial_seed(seed, i)"},
      {"time-step", "s", "0.0005 .. 0.01", "fixed physics and control step"},
      {"time-limit", "s", "0.1 .. 3600", "simulated time after which a trial still moving is non-converged"},
      {"settle-tolerance", "m", "1e-6 .. 0.1", "converged: the pose moved less than this (SE(2) distance)..."},
      {"settle-window", "s", "0.05 .. 60", "... over this much simulated time"},
      {"compare", "name", "theta | pose", "coordinates of the final configurations compared"},
      {"epsilon", "rad or m", "> 0", "equivalence margin (an angle for theta, a length for pose)"},
      {"bootstrap-resamples", "", "100 .. 100000", "percentile bootstrap resamples"},
      {"permutations", "", "99 .. 100000", "energy-distance permutation test permutations"},
      {"confidence", "", "0.5 .. 0.999", "overall confidence of the verdict's two intervals"},
      {"success-margin", "", "0.01 .. 1", "success rates whose difference is within this are equivalent"},
      {"power", "", "0.5 .. 0.99", "the minimum trials give the success-rate test this power ..."},
      {"design-success", "", "0.05 .. 1", "... when both protocols succeed this often"},
      {"max-trials", "", "1 .. 100000", "`--trials auto`: trials per side at the last look"},
  };
  return keys;
}

void ScenarioOverrides::append(const ScenarioOverrides& later) {
  setters_.insert(setters_.end(), later.setters_.begin(), later.setters_.end());
}

void ScenarioOverrides::apply_to(ScenarioSettings& settings) const {
  for (const Setter& set : setters_) set(settings);
}

}  // namespace iinv::sim
