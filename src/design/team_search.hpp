#pragma once
/// Exact branch-and-bound over the team choice: the least-cost team with at most a given number of bodies,
/// and a lower-bound tree (team_tree.hpp) proving that no team costs less.
#include <cstdint>
#include <map>

#include "design/team_tree.hpp"
#include "prover/search.hpp"

namespace iinv::design {

/// A team's least additions from the catalogue's parts, found by the prover on its covering problem: the
/// brute-force baselines' price of a team (tests, bench/design). The search never asks for it: its
/// incumbents come from the team LP and its fixed teams from "below this?" questions (docs/design.md).
struct TeamEvaluation {
  bool complete = false;   // false: the budget ran out
  std::uint64_t cost = 0;  // robots plus least additions (>= no_team_cost: it does not serve)
  calc::ResourceCounts additions;
};
TeamEvaluation evaluate_team(const TeamProblem& p, const Team& team, prover::Budget& budget);

struct LeastTeam {
  enum class Status { found, none, budget } status = Status::budget;
  std::uint64_t cost = 0;         // the least cost (found) or the best found so far (budget)
  std::uint64_t lower_bound = 0;  // what is proved: every team costs at least this much
  Team team;
  calc::ResourceCounts additions;
  calc::Assignment installation;  // A's agents on the team's covers, needing exactly `additions`
  /// Proves that every team of at most `max_bodies` bodies costs at least `threshold` (= cost when found,
  /// no_team_cost when none); it has open leaves when the budget ran out.
  TeamNode tree;
  std::uint64_t threshold = 0;
  std::uint64_t max_bodies = 0;
  std::uint64_t nodes = 0;  // team nodes searched (the prover's nodes are in the budget too)
};

class TeamLp;

LeastTeam least_team(const TeamProblem& p, std::uint64_t max_bodies, prover::Budget& budget);
/// The same on a team LP the caller keeps for the problem (a chain of searches shares its basis). With
/// `previous` (the chain's last least team, more bodies than `max_bodies` allows), each team one body short of
/// it, on its installation, is an incumbent before the root: on a front where each body less costs a
/// part more, one of them is usually the least.
LeastTeam least_team(const TeamProblem& p, std::uint64_t max_bodies, prover::Budget& budget, TeamLp& lp,
                     const LeastTeam* previous = nullptr);

}  // namespace iinv::design
