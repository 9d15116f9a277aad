#pragma once
/// A design query end to end (docs/design.md): for each task protocol the least teams at each body bound,
/// the Pareto front over (total cost, added communication k*, bodies), a kernel-checked certificate that
/// each front team serves its task, and checked trees that nothing cheaper does.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "design/team_search.hpp"
#include "design/team_ties.hpp"
#include "elab/model.hpp"
#include "prover/claims.hpp"

namespace iinv::design {

struct DesignQuery {
  std::string text;
  std::vector<std::string> tasks;
  std::string catalogue;
  std::optional<std::uint64_t> max_bodies;
  std::optional<std::uint64_t> max_bits;
};
DesignQuery query_of(const elab::Design& d);

/// One least-cost search of a task: every team of at most `max_bodies` bodies, and the tree's check.
struct TaskSolve {
  LeastTeam least;
  std::string check_error;  // "" when the checker accepted the tree (and it has no open leaves)
};

struct TaskDesign {
  std::string task;
  std::string error;  // the task cannot be designed for (then nothing else is set)
  std::optional<TeamProblem> problem;
  bool excluded_by_bits = false;  // its k* exceeds max-bits: not searched
  std::vector<TaskSolve> solves;  // body bounds decreasing
};

/// Evidence that no team cheaper than a point serves a task at no more bits and bodies.
struct NoCheaper {
  std::size_t task = 0;
  std::size_t solve = 0;           // which of the task's solves covers the point's body count
  std::uint64_t channel_cost = 0;  // the least its channels cost within the point's bits (team_channels.hpp)
  bool too_few_bodies = false;     // the point has fewer bodies than the task has agents: nothing to prove
};

/// Another team at a point's very (cost, bits, bodies): for the point's task or another at the same bits.
struct TiedPoint {
  std::size_t task = 0;
  Team team;
  calc::ResourceCounts additions;
  std::size_t plan = 0;         // the channels it buys: its task's plans[plan]
  prover::ClaimResult serving;  // `TASK <=k TEAM + R`, decided and kernel-checked like the point's
};

struct FrontPoint {
  std::size_t task = 0;
  std::uint64_t cost = 0;
  std::uint64_t bits = 0;
  std::uint64_t bodies = 0;
  Team team;
  calc::ResourceCounts additions;
  calc::Assignment installation;  // the search's, handed to the serving claim
  std::size_t plan = 0;           // the channels it buys: its task's plans[plan] (0: none)
  bool proved = false;            // found by a complete search (false: the best found within budget)
  std::uint64_t lower_bound = 0;  // what is proved of this point's cost
  prover::ClaimResult serving;    // `TASK <=k TEAM + R`, decided and kernel-checked
  std::vector<NoCheaper> no_cheaper;
  /// Ties (proved points only): the other teams here, the first tie_list_cap of them; `teams_here` counts
  /// every team at the point, this one included, and is a lower bound when `ties_complete` is false.
  std::vector<TiedPoint> ties;
  std::uint64_t teams_here = 1;
  bool ties_complete = true;
};

struct DesignResult {
  DesignQuery query;
  std::vector<TaskDesign> tasks;
  std::vector<FrontPoint> front;  // by cost, then bits, then bodies
  bool budget_exhausted = false;
  bool input_error = false;
  std::string error;
  bool certificates_ok = true;  // every serving certificate and no-cheaper tree accepted
  std::uint64_t nodes = 0;
  /// Against a `design` declaration's expectation: true as written, false not, nullopt unknown (budget).
  std::optional<bool> as_written;
  std::string verdict_detail;
};

DesignResult run_design(const elab::Model& model, const DesignQuery& query, const prover::ProverOptions& options);

/// Compares a result with a declaration's expectation (sets as_written and verdict_detail).
void judge(DesignResult& r, const elab::Design& expected);

/// The exit code of docs/design.md: 0 as written (or a front found), 1 not as written (or no team
/// serves), 2 input errors, 3 budget.
int exit_code(const std::vector<DesignResult>& results);
int exit_code(const DesignResult& r);

}  // namespace iinv::design
