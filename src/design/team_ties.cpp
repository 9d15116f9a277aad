#include "design/team_ties.hpp"

#include <algorithm>
#include <cmath>

#include "design/team_bound.hpp"
#include "design/team_lp.hpp"

namespace iinv::design {

namespace {

class TieSearch {
 public:
  TieSearch(const TeamProblem& p, std::uint64_t bodies, std::uint64_t cost, const Team& known, std::size_t list_cap,
            std::uint64_t budget_nodes)
      : p_(exactly(p, bodies)),
        bodies_(bodies),
        cost_(cost),
        known_(known),
        list_cap_(list_cap),
        budget_(budget_nodes),
        lp_(p_) {}

  Ties run() {
    TeamRegion region = full_region(p_);
    node(region);
    out_.complete = !budget_.exhausted;
    out_.nodes = budget_.nodes_used;
    return std::move(out_);
  }

 private:
  // The same problem with the body count pinned: the bound and the LP then see only teams of that size.
  static TeamProblem exactly(const TeamProblem& p, std::uint64_t bodies) {
    TeamProblem q = p;
    q.min_bodies = bodies;
    q.max_bodies = bodies;
    return q;
  }

  void node(TeamRegion& region) {
    if (!budget_.spend()) return;
    const TeamLpSolution lp = lp_.solve(region, bodies_);
    std::array<calc::ResourceCounts, 2> prices;
    if (lp.solved) prices = lp.prices;
    const auto bound = team_price_bound(p_, region, bodies_, prices);
    if (!bound || *bound > cost_) return;  // nothing here, or everything here is dearer
    std::size_t type = region.size();
    for (std::size_t r = 0; r < region.size(); ++r) {
      const bool open = region[r].lo < region[r].hi;
      if (open && (type == region.size() || region[r].hi - region[r].lo > region[type].hi - region[type].lo)) type = r;
    }
    if (type == region.size()) return single(region);
    const calc::CountInterval whole = region[type];
    const double at = lp.solved ? std::floor(lp.bodies[type]) : static_cast<double>(whole.lo);
    const std::uint64_t v = std::clamp(static_cast<std::uint64_t>(std::max(0.0, at)), whole.lo, whole.hi - 1);
    for (const calc::CountInterval c : {calc::CountInterval{whole.lo, v}, calc::CountInterval{v + 1, whole.hi}}) {
      region[type] = c;
      node(region);
      if (budget_.exhausted) break;
    }
    region[type] = whole;
  }

  // One team: it ties when some assignment's additions cost at most what the point leaves after its robots.
  void single(const TeamRegion& region) {
    Team t;
    for (const calc::CountInterval& c : region) t.push_back(c.lo);
    if (TeamProblem::bodies(t) != bodies_) return;
    if (t == known_) {  // the point's own team: its cost is the point's, nothing to search
      ++out_.count;
      return;
    }
    const std::uint64_t robots = p_.robot_cost(t);
    if (robots > cost_) return;
    const calc::CoveringProblem problem = problem_with_team(p_, t);
    const calc::DenseCovering dense(p_.weighted, problem, calc::Measure{});
    const prover::LowerBoundProof proof = prover::prove_lower_bound(dense, cost_ - robots + 1, budget_);
    if (proof.status != prover::LowerBoundProof::Status::counterexample) return;
    ++out_.count;
    if (out_.teams.size() < list_cap_) out_.teams.push_back({t, calc::additions_needed(problem, proof.counterexample)});
  }

  TeamProblem p_;
  std::uint64_t bodies_;
  std::uint64_t cost_;
  Team known_;
  std::size_t list_cap_;
  prover::Budget budget_;
  TeamLp lp_;
  Ties out_;
};

}  // namespace

Ties tied_teams(const TeamProblem& p, std::uint64_t bodies, std::uint64_t cost, const Team& known, std::size_t list_cap,
                std::uint64_t budget_nodes) {
  return TieSearch(p, bodies, cost, known, list_cap, budget_nodes).run();
}

}  // namespace iinv::design
