#include "sim/stats/equivalence_decision.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/physics/random.hpp"
#include "sim/stats/success_rates.hpp"

namespace iinv::sim {

namespace {

constexpr std::uint64_t most_trials = 100000;

std::uint64_t ceil_trials(double n) {
  if (!std::isfinite(n) || n > static_cast<double>(most_trials)) return most_trials;
  return static_cast<std::uint64_t>(std::ceil(n));
}

// Trials per side at which the observed difference would sit z standard errors from the margin (the
// interval then clears it), with Agresti-Caffo's shrunken rates so that 0/n and n/n have a variance.
std::uint64_t trials_to_decide_success(const SideOutcomes& a, const SideOutcomes& b, std::uint64_t n, double z,
                                       double margin) {
  const double nn = static_cast<double>(n);
  const double pa = (static_cast<double>(a.successes) + 1) / (nn + 2),
               pb = (static_cast<double>(b.successes) + 1) / (nn + 2);
  const double gap =
      std::abs(margin - std::abs(static_cast<double>(a.successes) - static_cast<double>(b.successes)) / nn);
  if (gap < 1e-9) return most_trials;
  return ceil_trials(z * z * (pa * (1 - pa) + pb * (1 - pb)) / (gap * gap));
}

// The interval's half width shrinks as 1 / sqrt(n): trials at which it would no longer reach epsilon.
std::uint64_t trials_to_decide_configurations(const EquivalenceResult& r, double epsilon) {
  const double half = (r.interval.high - r.interval.low) / 2, gap = std::abs(epsilon - r.statistic);
  if (gap < 1e-12) return most_trials;
  return ceil_trials(static_cast<double>(r.trials) * (half / gap) * (half / gap));
}

}  // namespace

std::uint64_t minimum_trials(const EquivalenceDesign& design) {
  return minimum_trials_for_power(design.success_margin, design.look_confidence(), design.power, design.design_success);
}

EquivalenceResult decide_equivalence(const SideOutcomes& a, const SideOutcomes& b, const Metric& metric,
                                     const EquivalenceDesign& design) {
  EquivalenceResult r;
  r.trials = std::min(a.configurations.size(), b.configurations.size());
  r.minimum_trials = minimum_trials(design);
  const double confidence = design.look_confidence();
  r.statistic = robust_hausdorff(a.configurations, b.configurations, metric);
  r.interval =
      bootstrap_hausdorff_interval(a.configurations, b.configurations, metric, splitmix64(design.seed ^ 0xB007ULL),
                                   design.bootstrap_resamples, confidence);
  r.configuration_verdict = equivalence_verdict(r.interval, design.epsilon);
  r.success_difference = success_difference_interval(a.successes, a.configurations.size(), b.successes,
                                                     b.configurations.size(), confidence);
  r.success_verdict = success_rate_verdict(r.success_difference, design.success_margin);
  r.energy = energy_permutation_test(a.configurations, b.configurations, metric, splitmix64(design.seed ^ 0xE4E5ULL),
                                     design.permutations);
  if (r.trials < r.minimum_trials) {
    r.trials_needed = r.minimum_trials;
    r.reason = fmt::format(
        "{} trials per side are fewer than the {} that give power {} to find success rates of {} "
        "within {} equivalent",
        r.trials, r.minimum_trials, design.power, design.design_success, design.success_margin);
    return r;
  }
  if (r.success_verdict == Verdict::different || r.configuration_verdict == Verdict::different) {
    r.verdict = Verdict::different;
  } else if (r.success_verdict == Verdict::equivalent && r.configuration_verdict == Verdict::equivalent) {
    r.verdict = Verdict::equivalent;
  } else {
    const double z = normal_quantile(1.0 - (1.0 - confidence) / 2.0);
    std::uint64_t needed = r.trials + 1;
    std::vector<std::string> open;
    if (r.success_verdict == Verdict::inconclusive) {
      needed = std::max(needed, trials_to_decide_success(a, b, r.trials, z, design.success_margin));
      open.push_back(fmt::format("the success-rate difference's interval [{:.3g}, {:.3g}] reaches the margin {}",
                                 r.success_difference.low, r.success_difference.high, design.success_margin));
    }
    if (r.configuration_verdict == Verdict::inconclusive) {
      needed = std::max(needed, trials_to_decide_configurations(r, design.epsilon));
      open.push_back(fmt::format("the robust Hausdorff interval [{:.3g}, {:.3g}] contains epsilon {:.3g}",
                                 r.interval.low, r.interval.high, design.epsilon));
    }
    r.trials_needed = needed;
    r.reason = fmt::format("{}", fmt::join(open, " and "));
  }
  return r;
}

}  // namespace iinv::sim
