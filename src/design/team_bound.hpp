#pragma once
/// The team price bound (docs/design.md, "Proofs"): for prices y on each resource type and pool, every
/// team in a region costs at least  sum over A's groups of count * (cheapest cover at y)
///   + min over the region's teams of sum_r n_r * (cost_r - y . supply_r).
/// It is weak (Lagrangian) duality for the team integer program, so any prices within [0, weight] give a
/// true bound; the search takes them from an LP, the checker only evaluates them.
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

/// The same bound at one price vector, its region-free parts computed once: A's side and every type's
/// reduced cost depend on the prices alone, and a search prices many regions (a node's children) at the
/// same prices. bound() is team_price_bound's number, from the same sums.
class PricedTeams {
 public:
  __extension__ using Wide = __int128;  // prices times counts exceed 64 bits
  PricedTeams(const TeamProblem& p, const std::array<calc::ResourceCounts, 2>& prices);
  std::optional<std::uint64_t> bound(const TeamRegion& region, std::uint64_t min_bodies,
                                     std::uint64_t max_bodies) const;
  const std::array<calc::ResourceCounts, 2>& prices() const { return prices_; }

 private:
  std::array<calc::ResourceCounts, 2> prices_;
  Wide demand_ = 0;                                    // A's groups at their cheapest covers
  std::vector<std::pair<Wide, std::size_t>> reduced_;  // (reduced cost, type), ascending
};

/// The prices of the last LPs a search solved, oldest first. Any prices give a true bound, so a region its
/// parent's prices leave open may be closed by a neighbour's (the branch's last solves lie next to it) at
/// O(types) each, where its own LP costs a factorization.
class RecentPrices {
 public:
  static constexpr std::size_t kept = 8;
  void remember(std::shared_ptr<const PricedTeams> priced);
  /// The first kept prices other than `skip` whose bound over the region's teams of [min_bodies, max_bodies]
  /// bodies is at least `at_least`, or that find no such team (then their bound is 0); nullptr when none.
  const PricedTeams* closing(const TeamRegion& region, std::uint64_t min_bodies, std::uint64_t max_bodies,
                             std::uint64_t at_least, const PricedTeams* skip = nullptr) const;

 private:
  std::deque<std::shared_ptr<const PricedTeams>> kept_;
};

/// Why `prices` may not be used (a price above its resource's weight), or "".
std::string team_price_error(const TeamProblem& p, const std::array<calc::ResourceCounts, 2>& prices);

}  // namespace iinv::design
