#pragma once
/// The LP relaxation of the team integer program, solved by COIN-OR's CLP: its duals are the prices of the
/// team price bound, its body counts guide the search's splits and roundings. Nothing is proved with it.
#include <array>
#include <memory>
#include <vector>

#include "design/team_tree.hpp"

class ClpSimplex;

namespace iinv::design {

struct TeamLpSolution {
  bool solved = false;
  std::array<calc::ResourceCounts, 2> prices;  // numerators over calc::price_scale, within the weights
  std::vector<double> bodies;                  // per robot type, fractional
  std::vector<std::vector<double>> covers;     // group -> cover -> agents, fractional (a rounding hint)
};

/// One model per task, shared by the chain of least-cost searches and the tie searches: each solve changes
/// only the bounds of the body counts and of the body total, so CLP's dual simplex starts from the last basis.
class TeamLp {
 public:
  explicit TeamLp(const TeamProblem& p);
  ~TeamLp();
  TeamLp(const TeamLp&) = delete;
  TeamLp& operator=(const TeamLp&) = delete;

  TeamLpSolution solve(const TeamRegion& region, std::uint64_t min_bodies, std::uint64_t max_bodies);

 private:
  const TeamProblem& p_;
  std::unique_ptr<ClpSimplex> model_;
  std::vector<calc::ResourceId> types_;  // the resources of the rows, (type, pool) row = 2 * index + pool
  int body_row_ = 0;
  int first_body_column_ = 0;
};

}  // namespace iinv::design
