// Statistics on synthetic data with known answers.
#include <gtest/gtest.h>

#include <numbers>

#include "sim/physics/random.hpp"
#include "sim/stats/equivalence.hpp"

namespace iinv::sim {
namespace {

std::vector<Configuration> thetas(const std::vector<double>& values) {
  std::vector<Configuration> result;
  for (double v : values) result.push_back({0, 0, v});
  return result;
}

// A 2-fold symmetric object (a rectangle): theta and theta + pi are the same configuration.
TEST(Equivalence, AngleReducedBySymmetry) {
  EXPECT_NEAR(reduced_angle_distance(0.1, 0.1 + std::numbers::pi, 2), 0.0, 1e-12);
  EXPECT_NEAR(reduced_angle_distance(0.1, 0.1 + std::numbers::pi, 1), std::numbers::pi, 1e-12);
  EXPECT_NEAR(reduced_angle_distance(0.05, -0.05 + std::numbers::pi / 2, 4), 0.1, 1e-12);
}

// d^2 = dx^2 + dy^2 + (rho dtheta)^2: a 3-4-5 triangle, and rho = 2 with dtheta = 0.5 gives 1.
TEST(Equivalence, PoseMetricOnSE2) {
  const Metric metric = pose_metric(2.0, 1);
  EXPECT_NEAR(metric({0, 0, 0}, {3, 4, 0}), 5.0, 1e-12);
  EXPECT_NEAR(metric({0, 0, 0}, {0, 0, 0.5}), 1.0, 1e-12);
}

// Points 0, 1, ..., 19 against the same shifted by 0.2: every nearest neighbour is 0.2 away (the shift is
// below half the spacing), so both directed quantiles, and the robust Hausdorff distance, are 0.2.
TEST(Equivalence, RobustHausdorffOfShiftedGrid) {
  std::vector<double> a, b;
  for (int i = 0; i < 20; ++i) {
    a.push_back(i * 0.1);
    b.push_back(i * 0.1 + 0.02);
  }
  EXPECT_NEAR(robust_hausdorff(thetas(a), thetas(b), theta_metric(1)), 0.02, 1e-12);
  EXPECT_EQ(robust_hausdorff(thetas(a), thetas(a), theta_metric(1)), 0.0);
}

// One outlier in twenty is below the 95th percentile's rank (ceil(0.95 * 20) = 19): ignored.
TEST(Equivalence, RobustHausdorffIgnoresOneOutlierInTwenty) {
  std::vector<double> a(20, 0.0), b(20, 0.0);
  a[0] = 1.0;
  EXPECT_EQ(robust_hausdorff(thetas(a), thetas(b), theta_metric(1)), 0.0);
}

std::vector<Configuration> normal_thetas(double mean, double sigma, int n, std::uint64_t seed) {
  Random random(seed);
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(random.normal(mean, sigma));
  return thetas(values);
}

// Two samples of N(0, 0.01): nearest-neighbour distances are tiny, so the interval sits far below
// eps = 0.1: equivalent. N(0, 0.01) against N(0.5, 0.01): every pairwise distance is 0.5 within
// 5 sigma of the difference (0.07), so the interval lies in [0.43, 0.57]: different within 0.1; an eps
// inside the interval is inconclusive (the rule: neither bound decides).
TEST(Equivalence, VerdictsOnSyntheticSamples) {
  const Metric metric = theta_metric(1);
  const auto a = normal_thetas(0.0, 0.01, 100, 1);
  const auto b = normal_thetas(0.0, 0.01, 100, 2);
  const auto c = normal_thetas(0.5, 0.01, 100, 3);
  const Interval same = bootstrap_hausdorff_interval(a, b, metric, 11, 300);
  EXPECT_EQ(equivalence_verdict(same, 0.1), Verdict::equivalent);
  const Interval shifted = bootstrap_hausdorff_interval(a, c, metric, 12, 300);
  EXPECT_EQ(equivalence_verdict(shifted, 0.1), Verdict::different);
  EXPECT_GT(shifted.low, 0.43);
  EXPECT_LT(shifted.high, 0.57);
  EXPECT_LT(shifted.low, shifted.high);
  EXPECT_EQ(equivalence_verdict(shifted, (shifted.low + shifted.high) / 2), Verdict::inconclusive);
}

// Identical samples: energy distance 0 and every permutation ties, so p = 1. A 50-sigma shift: no
// permutation reaches the observed statistic, so p = 1 / (1 + 199).
TEST(Equivalence, EnergyPermutationTest) {
  const Metric metric = theta_metric(1);
  const auto a = normal_thetas(0.0, 0.01, 30, 1);
  const PermutationTest same = energy_permutation_test(a, a, metric, 5, 199);
  EXPECT_NEAR(same.statistic, 0.0, 1e-12);
  EXPECT_EQ(same.p_value, 1.0);
  const PermutationTest shifted = energy_permutation_test(a, normal_thetas(0.5, 0.01, 30, 2), metric, 5, 199);
  EXPECT_NEAR(shifted.p_value, 1.0 / 200.0, 1e-12);
}

}  // namespace
}  // namespace iinv::sim
