#pragma once
/// Covers: the instances one body needs to serve a demand, and the signature's choice among them.
#include <cstdint>
#include <optional>
#include <vector>

#include "calculus/demand.hpp"

namespace iinv::calc {

/// The instances placed on one body: exclusive units one for one, shared instances serving via `provides`.
using Cover = ResourceCounts;

/// True when `cover` serves every unit of `demand` (mechanics are met free).
bool covers(const ResourceTable& resources, const Cover& cover, const Demand& demand);

/// Steps the enumeration of minimal covers may take before it stops and says `capped`.
inline constexpr std::uint64_t cover_walk_cap = 1'000'000;

/// Every cover of `demand` that is minimal under inclusion, using only resources `allowed` holds
/// (any resource when null). Sorted. At most `cap` are produced, in at most cover_walk_cap steps; `capped`
/// says that the list may be short.
struct CoverList {
  std::vector<Cover> covers;
  bool capped = false;
};
CoverList minimal_covers(const ResourceTable& resources, const Demand& demand, const ResourceCounts* allowed,
                         std::size_t cap = 4096);

/// The signature's cover of one agent: least cost, then fewest instances, then the alphabetically
/// first sorted list of names (docs/language.md §5). Empty when the inventory cannot meet the demand.
struct SignatureCover {
  std::optional<Cover> cover;
  std::vector<Cover> tied;          // other covers equal in cost and count (the warning names them), up to a cap
  std::vector<ResourceId> missing;  // demands nothing in the inventory can serve
  /// False when the search stopped at signature_search_cap nodes: `cover` is the best found, not proved least.
  bool proved = true;
};
/// Nodes of the least-cover search before it stops with the best cover found.
inline constexpr std::uint64_t signature_search_cap = 1'000'000;
/// Tied covers listed at most.
inline constexpr std::size_t signature_tie_cap = 8;
/// Found by branch-and-bound over the inventory's servers (an exponential number of minimal covers is never
/// listed).
SignatureCover signature_cover(const ResourceTable& resources, const Demand& demand, const ResourceCounts& inventory);

}  // namespace iinv::calc
