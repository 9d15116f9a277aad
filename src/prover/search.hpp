#pragma once
/// Exact branch-and-bound over group cover counts: least additions, and lower-bound trees for the kernel.
#include <cstdint>
#include <optional>
#include <vector>

#include "calculus/bound_tree.hpp"

namespace iinv::prover {

/// Search nodes left; a verdict never depends on the machine's speed (LANGUAGE.md §5).
struct Budget {
  std::uint64_t nodes_left = 2'000'000;
  std::uint64_t nodes_used = 0;
  bool exhausted = false;
  bool spend() {
    if (nodes_left == 0) { exhausted = true; return false; }
    --nodes_left;
    ++nodes_used;
    return true;
  }
};

/// Either a tree proving measure >= threshold for every assignment, or an assignment below it.
struct LowerBoundProof {
  enum class Status { proved, counterexample, budget } status = Status::budget;
  calc::BoundNode tree;
  calc::Assignment counterexample;
};

/// Searches take their prices from the LP relaxation once the problem has at least this many cover counts
/// (all groups together); below that least-cost searches use a subgradient ascent and "does R suffice?"
/// counting alone (docs/calculus.md).
inline constexpr std::size_t default_lp_from_counts = 32;
/// Nodes a lower-bound tree may have before the search gives up (the kernel accepts up to 1,000,000).
inline constexpr std::size_t default_tree_cap = 200'000;

LowerBoundProof prove_lower_bound(const calc::DenseCovering& dense, std::uint64_t threshold, Budget& budget,
                                  std::size_t tree_cap = default_tree_cap,
                                  std::size_t lp_from_counts = default_lp_from_counts);

/// The least measure, one assignment achieving it, and every distinct least addition multiset
/// (minimal under inclusion), up to `alternative_cap`.
struct Optimum {
  bool complete = false;   // false: budget ran out, nothing below is certain
  std::uint64_t value = 0;
  calc::Assignment witness;
  std::vector<calc::ResourceCounts> least_additions;
  bool alternatives_capped = false;
};

Optimum minimize(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                 const calc::Measure& measure, Budget& budget, std::size_t alternative_cap = 16,
                 std::size_t lp_from_counts = default_lp_from_counts);

/// A complete assignment with measure 0, if one exists (does B + extra serve A?).
struct Feasibility {
  enum class Status { feasible, infeasible, budget } status = Status::budget;
  calc::Assignment witness;  // when feasible
  calc::BoundNode tree;      // when infeasible: proves measure >= 1
};
Feasibility find_installation(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                              const calc::ResourceCounts& extra, Budget& budget,
                              std::size_t lp_from_counts = default_lp_from_counts);

}  // namespace iinv::prover
