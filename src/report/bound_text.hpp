#pragma once
/// Lower-bound trees told for people: the price argument of a leaf (weak duality in plain arithmetic)
/// and what a case split consisted of.
#include <ostream>

#include "calculus/bound_tree.hpp"

namespace iinv::report {

/// "At prices ..., every agent's cheapest cover costs ..., B's instances and the extra are worth ...,
/// so every installation ... at least N": the argument the kernel re-checks, for a leaf with prices at
/// the root (nothing decided), in the terms of `measure` (additions costing, or instances lacking).
void print_price_argument(std::ostream& out, const calc::ResourceTable& r, const calc::CoveringProblem& problem,
                          const calc::Measure& measure, const calc::ResourceCounts& prices, int indent);

/// Leaves closed by counting and by prices in a tree: what made each case impossible.
struct LeafCounts {
  std::size_t by_counting = 0;
  std::size_t by_prices = 0;
};
LeafCounts count_leaves(const calc::BoundNode& tree);

}  // namespace iinv::report
