#pragma once
/// Channels a team buys from its catalogue (docs/design.md, "Channels"): which of the task's channels to
/// carry, and the least cost of leaving at most k bits unmatched, for every k that a cheaper purchase
/// cannot reach. A team's bodies never bear on its channels (endpoints take no part in reductions), so
/// this staircase is computed once per task and added to the bodies' least costs.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calculus/protocol.hpp"
#include "elab/catalogue_model.hpp"

namespace iinv::design {

struct ChannelPlan {
  std::uint64_t cost = 0;             // of the channels bought
  std::uint64_t bits = 0;             // k*: the task's bits they leave unmatched
  std::vector<calc::Channel> bought;  // kind, bits and multiplicity of each channel bought
};

/// Plans by increasing cost and strictly decreasing bits; the first buys nothing (the task's own k*).
/// Exact: without limits, a bounded knapsack over the task's channels grouped by kind and size, each carried
/// by the cheapest offer of its kind with enough bits; with a `limit` on some offer, every purchase within
/// the limits, each matched largest task channel first (team_channels.cpp). An `error` past `plan_cap`
/// plans (or too many purchases to enumerate).
struct ChannelPlans {
  std::vector<ChannelPlan> plans;
  std::string error;
};
inline constexpr std::size_t plan_cap = 4096;
ChannelPlans channel_plans(const std::vector<calc::Channel>& task, const std::vector<elab::CatalogueChannel>& offers);

/// `3 links of 1 bit, 1 broadcast of 8 bits`, or "" when nothing is bought.
std::string channels_text(const std::vector<calc::Channel>& bought);

/// The least cost of the channels that leave at most `bits` unmatched: the first plan within them, or
/// nullopt when no purchase gets that low.
std::optional<std::size_t> cheapest_plan_within(const std::vector<ChannelPlan>& plans, std::uint64_t bits);

}  // namespace iinv::design
