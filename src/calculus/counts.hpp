#pragma once
/// ResourceCounts: a multiset of resources (id -> number of instances or units), zero counts not stored.
#include <cstdint>
#include <functional>
#include <utility>

#include <boost/container/flat_map.hpp>
#include <boost/container/small_vector.hpp>

namespace iinv::calc {

using ResourceId = std::uint32_t;

/// Demands, covers and inventories name a handful of resources and are copied and merged all the time:
/// with std::map every entry was its own allocation, and parse+check of a large spec spent most of its
/// time in malloc and free (bench/core/throughput_bench.cpp). Boost's flat_map keeps the entries sorted
/// in one small_vector (four inline, so most counts never allocate); iteration is in id order and
/// comparison lexicographic, as for std::map. Unlike std::map, an insertion may move the entries: never
/// hold a reference or an iterator across one (`c[a] = c[b]` included).
using ResourceCounts =
    boost::container::flat_map<ResourceId, std::uint64_t, std::less<ResourceId>,
                               boost::container::small_vector<std::pair<ResourceId, std::uint64_t>, 4>>;

}  // namespace iinv::calc
