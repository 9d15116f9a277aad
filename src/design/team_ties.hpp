#pragma once
/// The teams that tie at one front point: every team of exactly a point's bodies whose least cost is the
/// point's cost, found by a branch over body counts pruned by the team price bound (docs/design.md, "Ties").
#include <cstdint>
#include <vector>

#include "design/team_tree.hpp"
#include "prover/search.hpp"

namespace iinv::design {

struct TiedTeam {
  Team team;
  calc::ResourceCounts additions;  // what it adds at that cost
  calc::Assignment installation;   // A's agents on its covers, needing exactly `additions`
};

struct Ties {
  std::vector<TiedTeam> teams;  // the first `list_cap` found, in the branch's (deterministic) order
  std::uint64_t count = 0;      // teams found; every tied team when `complete`
  bool complete = false;        // false: the tie budget ran out, `count` is a lower bound
  std::uint64_t nodes = 0;      // spent
};

/// Search nodes (the branch's and the prover's together) one point's tie search may spend, and all the
/// points of one query together. Budgets of their own, not the query's: listing ties never turns a proved
/// front into an unknown one. Where many teams nearly tie, the price bound prunes little, so the tie
/// search is the part of a query that can grow; a front of hundreds of points shares these nodes.
inline constexpr std::uint64_t tie_budget = 2'000;
inline constexpr std::uint64_t query_tie_budget = 20'000;
inline constexpr std::size_t tie_list_cap = 16;

/// Every team of `bodies` bodies costing `cost`, with additions at that cost. Requires that no team of at
/// most `bodies` bodies costs less (the point is proved), so "costs at most `cost`" means "ties". `known`
/// (the point's own team) is counted but not listed.
Ties tied_teams(const TeamProblem& p, std::uint64_t bodies, std::uint64_t cost, const Team& known = {},
                std::size_t list_cap = tie_list_cap, std::uint64_t budget_nodes = tie_budget);
class TeamLp;
/// The same on the task's team LP (the least-cost searches' own: no model built per point). With `proof`, a
/// tree proving that every team of at most `bodies` or more bodies costs at least `cost`, only its leaves
/// whose bound is not above `cost` are searched: every other leaf's region holds no team at that cost.
Ties tied_teams(const TeamProblem& p, TeamLp& lp, std::uint64_t bodies, std::uint64_t cost, const Team& known,
                std::size_t list_cap, std::uint64_t budget_nodes, const TeamNode* proof = nullptr);

}  // namespace iinv::design
