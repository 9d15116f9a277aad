#include "sim/campaign/sequential_plan.hpp"

#include <algorithm>

#include "sim/campaign/campaign.hpp"

namespace iinv::sim {

SequentialPlan sequential_plan(const ScenarioSettings& settings) {
  // More looks lower each look's confidence, which raises the first look's minimum and so can only shorten
  // the doubling schedule: the smallest split that covers its own schedule exists and is the least penalty.
  for (int looks = 1;; ++looks) {
    ScenarioSettings split = settings;
    split.looks = looks;
    const std::uint64_t first = minimum_trials(equivalence_design(split));
    SequentialPlan plan;
    plan.looks = looks;
    if (first >= settings.max_trials) {
      plan.look_sizes = {settings.max_trials};
    } else {
      for (std::uint64_t n = first; n < settings.max_trials; n *= 2) plan.look_sizes.push_back(n);
      plan.look_sizes.push_back(settings.max_trials);
    }
    if (static_cast<int>(plan.look_sizes.size()) <= looks) return plan;
  }
}

}  // namespace iinv::sim
