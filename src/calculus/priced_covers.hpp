#pragma once
/// Covers by price, for demands with too many minimal covers to list (docs/calculus.md, "Covers left
/// out"): the least-priced minimal cover, every minimal cover below a price, and the check that a cover
/// list with prices leaves out only covers that cannot bring an assignment below a tree's threshold.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "calculus/covering.hpp"

namespace iinv::calc {

/// Prices of resources, numerators over price_scale; a resource not named costs nothing.
using CoverPrices = ResourceCounts;
__extension__ using WidePrice = __int128;

/// What lets the kernel leave covers out of a tree: prices for resources, and per group (empty for a group
/// whose list is complete) a share of each shared demand's resource, numerators over price_scale, such that
/// no server's shares of the demands it serves add up to more than its price. The shares are a feasible dual
/// of the group's set-cover LP: they bound what the unserved demands of a partial cover still cost, which
/// lets the walk below cut most partial covers (without them it falls back on a weaker bound alone).
struct LeftOutEvidence {
  CoverPrices prices;
  std::vector<ResourceCounts> shares;
  bool empty() const { return prices.empty() && shares.empty(); }
  bool operator==(const LeftOutEvidence&) const = default;
};

/// The price of a cover: the sum of its instances' prices.
WidePrice cover_price(const Cover& cover, const CoverPrices& prices);

/// Every minimal cover of `demand` (over all resources) whose price is below `below`, sorted; the walk prunes
/// a partial cover once what it holds plus a bound on the rest reaches `below`. `capped` when the walk took
/// cover_walk_cap steps or found `cap` covers.
CoverList minimal_covers_below(const ResourceTable& resources, const Demand& demand, const CoverPrices& prices,
                               WidePrice below, std::size_t cap, const ResourceCounts& shares = {});

/// A minimal cover of least price (ties: the first the walk finds) within `steps` steps of the walk; past
/// them the cheapest found, and `proved` (when given) says which. Only covers priced below `below` count
/// (the walk cuts at it). None when no cover was found.
std::optional<Cover> least_priced_cover(const ResourceTable& resources, const Demand& demand, const CoverPrices& prices,
                                        const ResourceCounts& shares = {}, std::uint64_t steps = cover_walk_cap,
                                        bool* proved = nullptr,
                                        WidePrice below = std::numeric_limits<WidePrice>::max());

/// A price that no minimal cover of `demand` goes below: its exclusive units' price plus the walk's bound on
/// the shared demands, the larger of the ratio bound and the sum of the shares.
WidePrice cover_price_floor(const ResourceTable& resources, const Demand& demand, const CoverPrices& prices,
                            const ResourceCounts& shares);

/// Why `evidence` cannot leave covers of `problem` out under `measure` (a price on a mechanics resource or
/// above the resource's weight or largest_price; shares for a demand the group lacks, or adding up to more
/// than some server's price), or "".
std::string left_out_error(const ResourceTable& resources, const CoveringProblem& problem, const Measure& measure,
                           const LeftOutEvidence& evidence);

/// For the groups of `problem` whose lists are incomplete (`DemandGroup::all_listed` false): every minimal
/// cover that some assignment would need to come in below `threshold`, given the evidence, and that is not
/// listed. Empty `missing` and `capped` false: a lower-bound tree over the listed covers proves the bound
/// for every assignment (priced_covers.cpp says why).
struct LeftOut {
  std::vector<std::pair<std::size_t, Cover>> missing;  // (group, cover)
  bool capped = false;
};
LeftOut covers_left_out(const ResourceTable& resources, const CoveringProblem& problem, const Measure& measure,
                        std::uint64_t threshold, const LeftOutEvidence& evidence, std::size_t cap = 4096);

/// True when `cover` is a minimal cover of `demand`: exactly its exclusive units, and shared instances each
/// one, every one serving some demand no other serves.
bool is_minimal_cover(const ResourceTable& resources, const Cover& cover, const Demand& demand);

}  // namespace iinv::calc
