#pragma once
/// Lower-bound trees (LANGUAGE.md §7): a case split over how many agents of a group take a cover,
/// whose leaves carry bounds recomputed by counting. The prover builds them; the kernel checks them.
#include <cstdint>
#include <vector>

#include "calculus/covering.hpp"

namespace iinv::calc {

struct BoundChild;

struct BoundNode {
  /// A leaf claims DenseCovering::lower_bound(state) >= the tree's threshold; `bound` is that value.
  bool leaf = true;
  std::uint64_t bound = 0;
  /// An inner node splits the count of agents of `group` that take cover `cover`.
  std::size_t group = 0;
  std::size_t cover = 0;
  std::vector<BoundChild> children;
};

/// One case of a split: the counts in `range`, and the subtree for them.
struct BoundChild {
  CountInterval range;
  BoundNode node;
};

/// Number of nodes in a tree.
std::size_t tree_size(const BoundNode& n);

}  // namespace iinv::calc
