#pragma once
/// Exact branch-and-bound over group cover counts: least additions, and lower-bound trees for the kernel.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calculus/bound_tree.hpp"

namespace iinv::prover {

/// Search nodes a claim may spend when the user gives no --budget.
inline constexpr std::uint64_t default_budget = 2'000'000;

/// What a search is doing, for a progress line: the phase, the best value found so far, the best proved bound.
struct SearchProgress {
  const char* phase = "";
  std::optional<std::uint64_t> incumbent;
  std::uint64_t bound = 0;
};

struct Budget;
/// Told about a running search every `Budget::tick_every` nodes (a progress line on a terminal).
class BudgetObserver {
 public:
  virtual ~BudgetObserver() = default;
  /// A claim (or a reduction) starts; its searches tick until `end`.
  virtual void begin(const std::string& label) = 0;
  virtual void on_tick(const Budget& budget) = 0;
  virtual void end() = 0;
};

/// Search nodes left; a verdict never depends on the machine's speed (docs/calculus.md, "Budgets"),
/// unless the user also sets a time limit, which ends the search like an empty budget.
struct Budget {
  Budget() = default;
  explicit Budget(std::uint64_t nodes) : nodes_left(nodes) {}

  std::uint64_t nodes_left = default_budget;
  std::uint64_t nodes_used = 0;
  bool exhausted = false;
  std::optional<std::chrono::steady_clock::time_point> deadline;
  bool out_of_time = false;
  /// Set by another thread to stop the search at its next tick (an editor's newer text makes it moot).
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled = false;
  BudgetObserver* observer = nullptr;
  SearchProgress progress;

  static constexpr std::uint64_t tick_every = 1024;  // a power of two

  bool spend() {
    if (nodes_left == 0) {
      exhausted = true;
      return false;
    }
    --nodes_left;
    ++nodes_used;
    if ((nodes_used & (tick_every - 1)) == 0 && (observer || deadline || cancel)) tick();
    return true;
  }
  /// The reason it ran out, for "unknown (...)".
  const char* why() const { return cancelled ? "cancelled" : out_of_time ? "time limit" : "budget"; }

 private:
  void tick();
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
  bool searched = false;  // false: not searched (the verdict did not need it)
  bool complete = false;  // false: budget ran out; `value` and the list are the best found, not the least
  std::uint64_t value = 0;
  std::uint64_t lower_bound = 0;  // proved: no assignment is cheaper (equals `value` when complete)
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
