#include "design/team_ties.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "design/team_bound.hpp"
#include "design/team_lp.hpp"
#include "design/team_pricer.hpp"
#include "prover/lp_relaxation.hpp"

namespace iinv::design {

namespace {

constexpr double integral_tolerance = 1e-6;
// A node's LP team is peeled (below) only when at most this many of the boxes around it stay open at the
// node's prices: measured on the design bench, peeling pays on correlated labs, where the prices close
// nearly every box, and costs on random and specialists labs, where the open boxes each need an LP.
constexpr std::size_t peel_max_open = 2;

class TieSearch {
 public:
  TieSearch(const TeamProblem& p, TeamLp& lp, std::uint64_t bodies, std::uint64_t cost, const Team& known,
            std::size_t list_cap, std::uint64_t budget_nodes)
      : p_(p),
        bodies_(bodies),
        cost_(cost),
        known_(known),
        list_cap_(list_cap),
        budget_(budget_nodes),
        lp_(lp),
        pricer_(p) {}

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
  //
  // `guide`: the LP of the node that cut this region off (its optimum may lie outside). A region of one
  // team is first tried on the guide's covers, rounded: on a plateau of ties most singles tie so, and each
  // would otherwise solve an LP of its own only to round its covers the same way.
  void node(TeamRegion& region, const PricedTeams* parent_prices = nullptr, const TeamLpSolution* parent = nullptr,
            const TeamLpSolution* guide = nullptr) {
    if (!budget_.spend()) return;
    // The parent's prices bound a child too (any prices do): many regions close without an LP.
    if (parent_prices && (!parent_prices->prices()[0].empty() || !parent_prices->prices()[1].empty())) {
      const auto inherited = parent_prices->bound(region, bodies_, bodies_);
      if (!inherited || *inherited > cost_) return;
    }
    // So do the prices of the last LPs solved, the neighbours' in the branch's order: a region the
    // parent's prices leave open often lies where a neighbour's LP priced teams dearer than the cost.
    if (!parent && recent_.closing(region, bodies_, bodies_, cost_ + 1, parent_prices)) return;
    if (!parent && guide && guide->solved && one_team(region) && rounded_tie(team_of(region), *guide)) return;
    // The body count pinned: the LP and the bound see only teams of exactly the point's size.
    TeamLpSolution fresh;
    if (!parent) fresh = lp_.solve(region, bodies_, bodies_);
    const TeamLpSolution& lp = parent ? *parent : fresh;
    // A reused LP's prices are the parent's: its bound is already computed.
    std::shared_ptr<const PricedTeams> own;
    if (!parent) {
      own = std::make_shared<const PricedTeams>(p_, lp.solved ? lp.prices : std::array<calc::ResourceCounts, 2>{});
      recent_.remember(own);
      const auto bound = own->bound(region, bodies_, bodies_);
      if (!bound || *bound > cost_) return;  // nothing here, or everything here is dearer
    }
    const PricedTeams* priced = own ? own.get() : parent_prices;
    if (!parent && lp.solved && peel(region, lp, priced)) return;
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
      node(region, priced, keeps_optimum ? &lp : nullptr, &lp);
      if (budget_.exhausted) break;
    }
    region[type] = whole;
  }

  // The LP's team, when its body counts are whole: it is tried at once, and the rest of the region is cut
  // into the boxes that first differ from it at one type (the types before at the team's counts), each
  // priced at this node's prices before any LP. Splitting one range at a time reached the same team
  // through a chain of one or two nodes per type, whose siblings kept the earlier types' whole ranges:
  // larger boxes, which the prices closed less often. The team and the boxes tile the region.
  bool peel(TeamRegion& region, const TeamLpSolution& lp, const PricedTeams* priced) {
    Team t(region.size());
    bool open = false;
    for (std::size_t r = 0; r < region.size(); ++r) {
      const double v = std::round(lp.bodies[r]);
      if (std::abs(lp.bodies[r] - v) > integral_tolerance) return false;
      t[r] = std::clamp(static_cast<std::uint64_t>(std::max(0.0, v)), region[r].lo, region[r].hi);
      open = open || region[r].lo < region[r].hi;
    }
    if (!open) return false;
    const TeamRegion whole = region;
    // The boxes, in order: type r's counts below and above the team's, the types before r at the team's.
    std::vector<std::pair<std::size_t, calc::CountInterval>> boxes;
    for (std::size_t r = 0; r < region.size(); ++r) {
      if (whole[r].lo < t[r]) boxes.push_back({r, {whole[r].lo, t[r] - 1}});
      if (t[r] < whole[r].hi) boxes.push_back({r, {t[r] + 1, whole[r].hi}});
    }
    auto enter = [&](std::size_t i) {
      region = whole;
      for (std::size_t r = 0; r < boxes[i].first; ++r) region[r] = {t[r], t[r]};
      region[boxes[i].first] = boxes[i].second;
    };
    // Only where this node's prices close nearly every box: elsewhere the boxes' own LPs cost more than
    // the chain of splits, whose nodes mostly reuse this node's LP.
    std::size_t open_boxes = 0;
    for (std::size_t i = 0; i < boxes.size() && open_boxes <= peel_max_open; ++i) {
      enter(i);
      const auto bound = priced ? priced->bound(region, bodies_, bodies_) : std::optional<std::uint64_t>(0);
      if (bound && *bound <= cost_) ++open_boxes;
    }
    region = whole;
    if (open_boxes > peel_max_open) return false;
    if (budget_.spend()) {
      for (std::size_t r = 0; r < region.size(); ++r) region[r] = {t[r], t[r]};
      single(region, lp);
    }
    for (std::size_t i = 0; i < boxes.size() && !budget_.exhausted; ++i) {
      enter(i);
      node(region, priced, nullptr, &lp);
    }
    region = whole;
    return true;
  }

  static bool one_team(const TeamRegion& region) {
    return std::all_of(region.begin(), region.end(), [](const calc::CountInterval& c) { return c.lo == c.hi; });
  }
  static Team team_of(const TeamRegion& region) {
    Team t;
    for (const calc::CountInterval& c : region) t.push_back(c.lo);
    return t;
  }

  // Whether team t was counted as a tie on `lp`'s covers, rounded: the point's own team (its cost is the
  // point's, nothing to price), or an assignment whose additions cost at most what the point leaves after
  // t's robots. False says nothing: other covers may still tie. Not counted twice: every team lies in one
  // region, and a region answered here returns at once.
  bool rounded_tie(const Team& t, const TeamLpSolution& lp) {
    if (TeamProblem::bodies(t) != bodies_) return false;
    if (t == known_) {
      ++out_.count;
      return true;
    }
    const std::uint64_t robots = p_.robot_cost(t);
    if (robots > cost_ || !lp.solved) return false;
    // The team's covering problem has A's groups: the rounding and its price need only the base problem
    // (TeamPricer: DenseCovering::value's sums). Only a listed tie needs the team's own problem, for its
    // additions.
    const calc::PartialAssignment nothing_decided(p_.base.groups.size());
    calc::Assignment x = prover::round_to_assignment(p_.base, nothing_decided, lp.covers);
    // Not repaired by TeamPricer::improve as the least search's incumbents are: tried here and only before
    // the prover, it made substitutes 40 x 400 #1 of the design bench twice as slow (7 s against 3.4 s; the
    // repair itself was 2%), though single points at 20 x 400 got faster (docs/design.md, "Measured").
    if (!calc::assignment_shape_ok(p_.base, x) || robots + pricer_.additions_cost(t, x) > cost_) return false;
    ++out_.count;
    if (out_.teams.size() < list_cap_) {
      const calc::CoveringProblem problem = problem_with_team(p_, t);
      out_.teams.push_back({t, calc::additions_needed(problem, x), std::move(x)});
    }
    return true;
  }

  // One team: it ties when some assignment's additions cost at most what the point leaves after its robots.
  // The region's LP covers, rounded, are tried first: an assignment within the cost is a tie without a
  // search (the point is proved, so it costs exactly the point's cost).
  void single(const TeamRegion& region, const TeamLpSolution& lp) {
    const Team t = team_of(region);
    if (TeamProblem::bodies(t) != bodies_) return;
    if (rounded_tie(t, lp)) return;
    const std::uint64_t robots = p_.robot_cost(t);
    if (robots > cost_) return;
    const calc::CoveringProblem problem = problem_with_team(p_, t);
    const calc::DenseCovering dense(p_.weighted, problem, calc::Measure{});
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
  TeamPricer pricer_;
  RecentPrices recent_;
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
