#pragma once
/// Covers: the instances one body needs to serve a demand, and the signature's choice among them.
#include <optional>
#include <vector>

#include "calculus/demand.hpp"

namespace iinv::calc {

/// The instances placed on one body: exclusive units one for one, shared instances serving via `provides`.
using Cover = ResourceCounts;

/// True when `cover` serves every unit of `demand` (mechanics are met free).
bool covers(const ResourceTable& resources, const Cover& cover, const Demand& demand);

/// Every cover of `demand` that is minimal under inclusion, using only resources `allowed` holds
/// (any resource when null). Sorted. At most `cap` are produced; `capped` says so.
struct CoverList {
  std::vector<Cover> covers;
  bool capped = false;
};
CoverList minimal_covers(const ResourceTable& resources, const Demand& demand,
                         const ResourceCounts* allowed, std::size_t cap = 4096);

/// The signature's cover of one agent: least cost, then fewest instances, then the alphabetically
/// first sorted list of names (LANGUAGE.md §5). Empty when the inventory cannot meet the demand.
struct SignatureCover {
  std::optional<Cover> cover;
  std::vector<Cover> tied;  // other covers equal in cost and count (the warning names them)
  std::vector<ResourceId> missing;  // demands nothing in the inventory can serve
};
SignatureCover signature_cover(const ResourceTable& resources, const Demand& demand, const ResourceCounts& inventory);

}  // namespace iinv::calc
