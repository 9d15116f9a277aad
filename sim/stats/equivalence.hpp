#pragma once
/// Equivalence by simulation (docs/simulator.md, "Equivalence"): final configurations of two protocols
/// compared by a robust Hausdorff distance with a percentile bootstrap interval over trials, and an
/// energy-distance permutation test reported beside it. Every resampling uses a seeded local generator.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/physics/planar_geometry.hpp"

namespace iinv::sim {

/// A final configuration: the pose, compared either in theta alone or on SE(2).
using Configuration = Pose2;
using Metric = std::function<double(const Configuration&, const Configuration&)>;

/// |a - b| of orientations reduced by an object's `symmetry_order`-fold rotational symmetry [rad].
double reduced_angle_distance(double a, double b, int symmetry_order);
/// `compare theta`: the orientation distance reduced by symmetry.
Metric theta_metric(int symmetry_order);
/// `compare pose`: d^2 = dx^2 + dy^2 + (rho * dtheta)^2, dtheta reduced by symmetry, rho the radius of gyration.
Metric pose_metric(double radius_of_gyration, int symmetry_order);

/// max over a in A of the distance to its nearest b, at the given quantile (0.95: the 95th percentile).
double directed_quantile_distance(const std::vector<Configuration>& a, const std::vector<Configuration>& b,
                                  const Metric& metric, double quantile = 0.95);
/// The larger of the two directed 95th-percentile nearest-neighbour distances.
double robust_hausdorff(const std::vector<Configuration>& a, const std::vector<Configuration>& b, const Metric& metric,
                        double quantile = 0.95);

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// Percentile bootstrap of robust_hausdorff: both sets resampled with replacement, `resamples` times.
Interval bootstrap_hausdorff_interval(const std::vector<Configuration>& a, const std::vector<Configuration>& b,
                                      const Metric& metric, std::uint64_t seed, int resamples = 1000,
                                      double confidence = 0.95);

/// Energy distance 2 E|X-Y| - E|X-X'| - E|Y-Y'| (Szekely and Rizzo).
double energy_distance(const std::vector<Configuration>& a, const std::vector<Configuration>& b, const Metric& metric);

struct PermutationTest {
  double statistic = 0.0;
  double p_value = 1.0;  ///< (1 + #permutations at least as large) / (1 + permutations)
};
PermutationTest energy_permutation_test(const std::vector<Configuration>& a, const std::vector<Configuration>& b,
                                        const Metric& metric, std::uint64_t seed, int permutations = 999);

enum class Verdict { equivalent, different, inconclusive };
const char* verdict_name(Verdict verdict);
/// equivalent when the interval's upper bound is below epsilon, different when its lower bound is above.
Verdict equivalence_verdict(const Interval& interval, double epsilon);

}  // namespace iinv::sim
