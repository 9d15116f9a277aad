#pragma once
/// The team price bound (docs/design.md, "Proofs"): for prices y on each resource type and pool, every
/// team in a region costs at least  sum over A's groups of count * (cheapest cover at y)
///   + min over the region's teams of sum_r n_r * (cost_r - y . supply_r).
/// It is weak (Lagrangian) duality for the team integer program, so any prices within [0, weight] give a
/// true bound; the search takes them from an LP, the checker only evaluates them.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "calculus/covering.hpp"
#include "design/team_tree.hpp"

namespace iinv::design {

/// The bound rounded up (costs are integers), or nullopt when the region holds no team whose body count
/// lies within [min_bodies, max_bodies] (then every bound holds).
std::optional<std::uint64_t> team_price_bound(const TeamProblem& p, const TeamRegion& region, std::uint64_t max_bodies,
                                              const std::array<calc::ResourceCounts, 2>& prices);
/// The same over the teams of [min_bodies, max_bodies] bodies (a tie search pins the count).
std::optional<std::uint64_t> team_price_bound(const TeamProblem& p, const TeamRegion& region, std::uint64_t min_bodies,
                                              std::uint64_t max_bodies,
                                              const std::array<calc::ResourceCounts, 2>& prices);

/// Why `prices` may not be used (a price above its resource's weight), or "".
std::string team_price_error(const TeamProblem& p, const std::array<calc::ResourceCounts, 2>& prices);

}  // namespace iinv::design
