#pragma once
/// Lower-bound trees over the team choice (docs/design.md, "Proofs"): a case split over how many bodies of
/// each robot type a team takes, whose leaves bound the total cost of every team in their region.
#include <cstdint>
#include <vector>

#include "calculus/bound_tree.hpp"
#include "design/team_problem.hpp"

namespace iinv::design {

/// A box of teams: for each robot type an interval of body counts.
using TeamRegion = std::vector<calc::CountInterval>;

struct TeamChild;

struct TeamNode {
  enum class Kind {
    split,   // children tile the range of `type`
    priced,  // the team price bound at `prices` (on bodies, off-board) reaches the threshold
    fixed,   // one team: its robots' cost plus `additions` (a kernel lower-bound tree on its additions)
    open,    // not decided: the budget ran out here (an incomplete tree proves nothing)
  };
  Kind kind = Kind::priced;
  std::uint64_t bound = 0;                     // what the leaf claims (priced, fixed), or the best bound known (open)
  std::array<calc::ResourceCounts, 2> prices;  // numerators over calc::price_scale, per pool
  calc::BoundNode additions;
  std::uint64_t additions_threshold = 0;  // the kernel tree's threshold (0: robots alone suffice)
  std::size_t type = 0;
  std::vector<TeamChild> children;
};

struct TeamChild {
  calc::CountInterval range;
  TeamNode node;
};

std::size_t tree_size(const TeamNode& n);
/// The least bound over the tree's open leaves, or `threshold` when it has none.
std::uint64_t open_bound(const TeamNode& n, std::uint64_t threshold);

/// The root region of a problem: every type from 0 to its limit.
TeamRegion full_region(const TeamProblem& p);

}  // namespace iinv::design
