#include "calculus/cover_memo.hpp"

#include <stdexcept>
#include <utility>

namespace iinv::calc {

namespace {

// Looks up `key`, computing and keeping the value on a miss. The map's nodes never move, so the reference
// stays valid until the memo is cleared, which happens only here, before an insertion.
template <class Map, class Compute>
const typename Map::mapped_type& remembered(Map& map, typename Map::key_type key, Compute compute) {
  if (auto it = map.find(key); it != map.end()) return it->second;
  if (map.size() >= CoverMemo::most_entries) map.clear();
  return map.emplace(std::move(key), compute()).first->second;
}

}  // namespace

const CoverList& CoverMemo::minimal_covers(const Demand& demand, std::size_t cap) {
  return remembered(covers_, CoversKey{demand.units, demand.mechanics, cap},
                    [&] { return calc::minimal_covers(resources_, demand, nullptr, cap); });
}

const SignatureCover& CoverMemo::signature_cover(const Demand& demand, const ResourceCounts& inventory) {
  return remembered(signatures_, SignatureKey{demand.units, demand.mechanics, inventory},
                    [&] { return calc::signature_cover(resources_, demand, inventory); });
}

CoverList minimal_covers_of(const ResourceTable& resources, const Demand& demand, std::size_t cap, CoverMemo* memo) {
  if (!memo) return minimal_covers(resources, demand, nullptr, cap);
  if (&memo->resources() != &resources) throw std::logic_error("a cover memo used with another resource table");
  return memo->minimal_covers(demand, cap);
}

SignatureCover signature_cover_of(const ResourceTable& resources, const Demand& demand, const ResourceCounts& inventory,
                                  CoverMemo* memo) {
  if (!memo) return signature_cover(resources, demand, inventory);
  if (&memo->resources() != &resources) throw std::logic_error("a cover memo used with another resource table");
  return memo->signature_cover(demand, inventory);
}

}  // namespace iinv::calc
