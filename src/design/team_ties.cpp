#include "design/team_ties.hpp"

#include <algorithm>
#include <cmath>

#include "design/team_bound.hpp"
#include "design/team_lp.hpp"
#include "prover/lp_relaxation.hpp"

namespace iinv::design {

namespace {

constexpr double integral_tolerance = 1e-6;

class TieSearch {
 public:
  TieSearch(const TeamProblem& p, TeamLp& lp, std::uint64_t bodies, std::uint64_t cost, const Team& known,
            std::size_t list_cap, std::uint64_t budget_nodes)
      : p_(p), bodies_(bodies), cost_(cost), known_(known), list_cap_(list_cap), budget_(budget_nodes), lp_(lp) {}

  Ties run(const TeamNode* proof) {
    TeamRegion region = full_region(p_);
    if (proof) within(*proof, region);
    else node(region);
    out_.complete = !budget_.exhausted;
    out_.nodes = budget_.nodes_used;
    return std::move(out_);
  }

 private:
  // The least-cost search's leaves tile the teams; a leaf's bound holds for the teams of exactly `bodies_`
  // bodies in its region too, so a leaf above the cost holds no tie.
  void within(const TeamNode& n, TeamRegion& region) {
    if (budget_.exhausted) return;
    if (n.kind != TeamNode::Kind::split) {
      if (n.kind == TeamNode::Kind::open || n.bound <= cost_) node(region);
      return;
    }
    const calc::CountInterval whole = region[n.type];
    for (const TeamChild& c : n.children) {
      region[n.type] = c.range;
      within(c.node, region);
    }
    region[n.type] = whole;
  }

  // `parent`: the parent's LP solution when it lies within this region. It is then this region's LP
  // optimum too (a restriction that keeps the optimum), so solving again could neither prune (its bound is
  // the parent's, at most the cost) nor guide the split differently: it is reused.
  void node(TeamRegion& region, const std::array<calc::ResourceCounts, 2>& parent_prices = {},
            const TeamLpSolution* parent = nullptr) {
    if (!budget_.spend()) return;
    // The parent's prices bound a child too (any prices do): many regions close without an LP.
    if (!parent_prices[0].empty() || !parent_prices[1].empty()) {
      const auto inherited = team_price_bound(p_, region, bodies_, bodies_, parent_prices);
      if (!inherited || *inherited > cost_) return;
    }
    // The body count pinned: the LP and the bound see only teams of exactly the point's size.
    TeamLpSolution fresh;
    if (!parent) fresh = lp_.solve(region, bodies_, bodies_);
    const TeamLpSolution& lp = parent ? *parent : fresh;
    std::array<calc::ResourceCounts, 2> prices;
    if (lp.solved) prices = lp.prices;
    if (!parent) {
      const auto bound = team_price_bound(p_, region, bodies_, bodies_, prices);
      if (!bound || *bound > cost_) return;  // nothing here, or everything here is dearer
    }
    std::size_t type = region.size();
    for (std::size_t r = 0; r < region.size(); ++r) {
      const bool open = region[r].lo < region[r].hi;
      if (open && (type == region.size() || region[r].hi - region[r].lo > region[type].hi - region[type].lo)) type = r;
    }
    if (type == region.size()) return single(region, lp);
    const calc::CountInterval whole = region[type];
    const double at = lp.solved ? std::floor(lp.bodies[type]) : static_cast<double>(whole.lo);
    const std::uint64_t v = std::clamp(static_cast<std::uint64_t>(std::max(0.0, at)), whole.lo, whole.hi - 1);
    for (const calc::CountInterval c : {calc::CountInterval{whole.lo, v}, calc::CountInterval{v + 1, whole.hi}}) {
      region[type] = c;
      const bool keeps_optimum = lp.solved && lp.bodies[type] >= static_cast<double>(c.lo) - integral_tolerance &&
                                 lp.bodies[type] <= static_cast<double>(c.hi) + integral_tolerance;
      node(region, prices, keeps_optimum ? &lp : nullptr);
      if (budget_.exhausted) break;
    }
    region[type] = whole;
  }

  // One team: it ties when some assignment's additions cost at most what the point leaves after its robots.
  // The region's LP covers, rounded, are tried first: an assignment within the cost is a tie without a
  // search (the point is proved, so it costs exactly the point's cost).
  void single(const TeamRegion& region, const TeamLpSolution& lp) {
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
    if (lp.solved) {
      const calc::PartialAssignment nothing_decided(problem.groups.size());
      calc::Assignment x = prover::round_to_assignment(problem, nothing_decided, lp.covers);
      if (calc::assignment_shape_ok(problem, x) && robots + dense.value(x) <= cost_)
        return tie(t, problem, std::move(x));
    }
    const prover::LowerBoundProof proof = prover::prove_lower_bound(dense, cost_ - robots + 1, budget_);
    if (proof.status != prover::LowerBoundProof::Status::counterexample) return;
    tie(t, problem, proof.counterexample);
  }

  void tie(const Team& t, const calc::CoveringProblem& problem, calc::Assignment x) {
    ++out_.count;
    if (out_.teams.size() < list_cap_) out_.teams.push_back({t, calc::additions_needed(problem, x), std::move(x)});
  }

  const TeamProblem& p_;
  std::uint64_t bodies_;
  std::uint64_t cost_;
  Team known_;
  std::size_t list_cap_;
  prover::Budget budget_;
  TeamLp& lp_;
  Ties out_;
};

}  // namespace

Ties tied_teams(const TeamProblem& p, std::uint64_t bodies, std::uint64_t cost, const Team& known, std::size_t list_cap,
                std::uint64_t budget_nodes) {
  TeamLp lp(p);
  return tied_teams(p, lp, bodies, cost, known, list_cap, budget_nodes, nullptr);
}

Ties tied_teams(const TeamProblem& p, TeamLp& lp, std::uint64_t bodies, std::uint64_t cost, const Team& known,
                std::size_t list_cap, std::uint64_t budget_nodes, const TeamNode* proof) {
  return TieSearch(p, lp, bodies, cost, known, list_cap, budget_nodes).run(proof);
}

}  // namespace iinv::design
