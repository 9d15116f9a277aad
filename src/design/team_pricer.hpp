#pragma once
/// What an assignment of A's agents to covers costs in additions on any team, without building the team's
/// covering problem: the searches round an LP into a candidate at nearly every node, and building a
/// covering problem and its dense view per candidate was most of a search's time on labs with many
/// covers. The value is DenseCovering::value's on problem_with_team (the same sums); a candidate that
/// improves on the incumbent is still priced by the covering problem before it is taken.
#include <array>
#include <cstdint>
#include <tuple>
#include <vector>

#include "design/team_problem.hpp"

namespace iinv::design {

class TeamPricer {
 public:
  explicit TeamPricer(const TeamProblem& p);
  /// The additions' cost of `x` (an assignment of shape p.base's) on `team`, at the search's weights.
  std::uint64_t additions_cost(const Team& team, const calc::Assignment& x) const;
  /// Repair by descent: moves one agent at a time to another cover of its group while that lowers the
  /// additions' cost on `team`, and returns the cost reached (additions_cost of the new `x`). Rounded LP
  /// covers often waste where a demand has several providers (one agent on each of two covers that one
  /// team could share); each move keeps x's shape, so the result is an assignment as good as any to price.
  std::uint64_t improve(const Team& team, calc::Assignment& x) const;

 private:
  struct Entry {
    std::size_t type;
    std::int64_t count;
  };
  std::vector<std::vector<std::vector<Entry>>> covers_;  // group -> cover -> entries
  std::vector<int> pools_;                               // per group
  std::vector<std::vector<Entry>> supply_;               // robot type -> what one body brings, of the types used
  std::vector<std::int64_t> weight_;
  std::vector<std::tuple<std::size_t, int, std::int64_t>> base_available_;  // (type, pool, count)
  // used[type][pool] less what is available on `team`: what is added is the positive part.
  std::vector<std::array<std::int64_t, 2>> excess(const Team& team, const calc::Assignment& x) const;
};

}  // namespace iinv::design
