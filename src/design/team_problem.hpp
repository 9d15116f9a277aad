#pragma once
/// The team-choice problem behind a design query (docs/design.md): a task protocol A, a catalogue's robot
/// types and addable parts, and for any team (robot-type counts) the covering problem of `A <= team + R`.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calculus/covering.hpp"
#include "design/team_channels.hpp"
#include "elab/model.hpp"

namespace iinv::design {

/// Bodies of each robot type, in catalogue order.
using Team = std::vector<std::uint64_t>;

struct RobotType {
  std::string robot;
  std::uint64_t cost = 0;
  std::uint64_t limit = 0;       // the catalogue's limit, or the problem's body bound
  calc::ResourceCounts supply;   // what one body brings: its signature when it uses its whole inventory
  calc::SkillId body_skill = 0;  // the synthetic skill that demands the inventory (see team_protocol)
};

struct TeamProblem {
  const calc::ResourceTable* resources = nullptr;  // the program's table (signatures, certificates)
  /// The same resources weighted for the search: a catalogue part at its catalogue price, anything else at
  /// `no_team_cost` (it cannot be added, so a team that lacks it does not serve).
  calc::ResourceTable weighted;
  calc::SkillTable skills;  // the program's skills plus one body skill per robot type
  calc::Protocol task;
  calc::CoveringProblem base;  // A's groups and covers, nothing available
  std::vector<RobotType> types;
  std::uint64_t min_bodies = 0;  // one body per agent of A (array elements counted)
  std::uint64_t max_bodies = 0;  // the query's bound, or the default of docs/design.md
  std::uint64_t task_bits = 0;   // k* of a team that buys no channels: every bit of A's channels is added
  /// The catalogue's channels: the least cost of each k* below task_bits (plans[0] buys nothing).
  std::vector<ChannelPlan> plans;
  /// More than any team of the search space costs with least additions: a cost at or above it means the
  /// team lacks a resource that cannot be added.
  std::uint64_t no_team_cost = 0;

  std::uint64_t robot_cost(const Team& t) const;
  static std::uint64_t bodies(const Team& t);
};

/// Builds the problem, or says why not (an agent of A whose demand no cover meets, a catalogue without robots).
struct TeamProblemOrError {
  std::optional<TeamProblem> problem;
  std::string error;
};
TeamProblemOrError make_team_problem(const elab::Model& model, const elab::Catalogue& catalogue,
                                     const calc::Protocol& task, std::optional<std::uint64_t> max_bodies);

/// The team as a protocol: one agent (an array when several) per robot type used, each running its body
/// skill, whose signature is therefore what the body brings; the channels it buys; no off-board resources.
calc::Protocol team_protocol(const TeamProblem& p, const Team& team, const std::vector<calc::Channel>& channels = {});
/// `Lily + 2 x Camel`
std::string team_name(const TeamProblem& p, const Team& team);
/// A's covering problem with the team's bodies available.
calc::CoveringProblem problem_with_team(const TeamProblem& p, const Team& team);

}  // namespace iinv::design
