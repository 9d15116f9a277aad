#include "sim/stats/equivalence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sim/physics/random.hpp"

namespace iinv::sim {

double reduced_angle_distance(double a, double b, int symmetry_order) {
  const double period = 2.0 * std::numbers::pi / std::max(1, symmetry_order);
  const double difference = std::fmod(std::abs(a - b), period);
  return std::min(difference, period - difference);
}

Metric theta_metric(int symmetry_order) {
  return [symmetry_order](const Configuration& a, const Configuration& b) {
    return reduced_angle_distance(a.theta, b.theta, symmetry_order);
  };
}

Metric pose_metric(double radius_of_gyration, int symmetry_order) {
  return [radius_of_gyration, symmetry_order](const Configuration& a, const Configuration& b) {
    const double angular = radius_of_gyration * reduced_angle_distance(a.theta, b.theta, symmetry_order);
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + angular * angular);
  };
}

namespace {

// The empirical quantile by the nearest-rank rule: the ceil(q n)-th smallest value.
double nearest_rank_quantile(std::vector<double> values, double quantile) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(quantile * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

}  // namespace

double directed_quantile_distance(const std::vector<Configuration>& a, const std::vector<Configuration>& b,
                                  const Metric& metric, double quantile) {
  if (a.empty() || b.empty()) throw std::invalid_argument("directed_quantile_distance: empty set");
  std::vector<double> nearest;
  nearest.reserve(a.size());
  for (const auto& x : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& y : b) best = std::min(best, metric(x, y));
    nearest.push_back(best);
  }
  return nearest_rank_quantile(std::move(nearest), quantile);
}

double robust_hausdorff(const std::vector<Configuration>& a, const std::vector<Configuration>& b, const Metric& metric,
                        double quantile) {
  return std::max(directed_quantile_distance(a, b, metric, quantile),
                  directed_quantile_distance(b, a, metric, quantile));
}

Interval bootstrap_hausdorff_interval(const std::vector<Configuration>& a, const std::vector<Configuration>& b,
                                      const Metric& metric, std::uint64_t seed, int resamples, double confidence) {
  Random random(seed);
  std::vector<double> statistics;
  statistics.reserve(static_cast<std::size_t>(resamples));
  std::vector<Configuration> resampled_a(a.size()), resampled_b(b.size());
  for (int r = 0; r < resamples; ++r) {
    for (auto& x : resampled_a) x = a[random.below(a.size())];
    for (auto& y : resampled_b) y = b[random.below(b.size())];
    statistics.push_back(robust_hausdorff(resampled_a, resampled_b, metric));
  }
  const double tail = (1.0 - confidence) / 2.0;
  return {nearest_rank_quantile(statistics, tail), nearest_rank_quantile(statistics, 1.0 - tail)};
}

double energy_distance(const std::vector<Configuration>& a, const std::vector<Configuration>& b, const Metric& metric) {
  auto mean_distance = [&](const std::vector<Configuration>& p, const std::vector<Configuration>& q) {
    double sum = 0.0;
    for (const auto& x : p)
      for (const auto& y : q) sum += metric(x, y);
    return sum / (static_cast<double>(p.size()) * static_cast<double>(q.size()));
  };
  return 2.0 * mean_distance(a, b) - mean_distance(a, a) - mean_distance(b, b);
}

PermutationTest energy_permutation_test(const std::vector<Configuration>& a, const std::vector<Configuration>& b,
                                        const Metric& metric, std::uint64_t seed, int permutations) {
  PermutationTest test;
  test.statistic = energy_distance(a, b, metric);
  std::vector<Configuration> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  Random random(seed);
  int at_least = 0;
  for (int p = 0; p < permutations; ++p) {
    for (std::size_t i = pooled.size() - 1; i > 0; --i) std::swap(pooled[i], pooled[random.below(i + 1)]);
    const std::vector<Configuration> first(pooled.begin(), pooled.begin() + static_cast<std::ptrdiff_t>(a.size()));
    const std::vector<Configuration> second(pooled.begin() + static_cast<std::ptrdiff_t>(a.size()), pooled.end());
    if (energy_distance(first, second, metric) >= test.statistic - 1e-12) ++at_least;
  }
  test.p_value = (1.0 + at_least) / (1.0 + permutations);
  return test;
}

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::equivalent: return "equivalent";
    case Verdict::different: return "different";
    case Verdict::inconclusive: return "inconclusive";
  }
  return "inconclusive";
}

Verdict equivalence_verdict(const Interval& interval, double epsilon) {
  if (interval.high < epsilon) return Verdict::equivalent;
  if (interval.low > epsilon) return Verdict::different;
  return Verdict::inconclusive;
}

}  // namespace iinv::sim
