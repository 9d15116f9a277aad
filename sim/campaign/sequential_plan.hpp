#pragma once
/// `--trials auto` (docs/simulator.md, "Sequential runs"): the trials per side at each look of a
/// sequential comparison. The first look has the minimum trials for the power at the per-look confidence,
/// each later look doubles them, the last is at most `max-trials`; the overall confidence is split evenly
/// over the looks (Bonferroni), so the error rates hold whichever look stops.
#include <cstdint>
#include <vector>

#include "scenario/scenario.hpp"

namespace iinv::sim {

struct SequentialPlan {
  std::vector<std::uint64_t> look_sizes;  ///< cumulative trials per side at each look
  int looks = 1;                          ///< the looks the confidence is split over (>= look_sizes.size())
};

SequentialPlan sequential_plan(const ScenarioSettings& settings);

}  // namespace iinv::sim
