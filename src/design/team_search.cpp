#include "design/team_search.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "design/team_bound.hpp"
#include "design/team_lp.hpp"
#include "design/team_pricer.hpp"
#include "prover/lp_relaxation.hpp"

namespace iinv::design {

TeamEvaluation evaluate_team(const TeamProblem& p, const Team& team, prover::Budget& budget) {
  TeamEvaluation out;
  const calc::CoveringProblem problem = problem_with_team(p, team);
  const prover::Optimum best = prover::minimize(p.weighted, problem, calc::Measure{}, budget, 1);
  if (!best.complete) return out;
  out.complete = true;
  out.cost = p.robot_cost(team) + best.value;
  if (!best.least_additions.empty()) out.additions = best.least_additions.front();
  return out;
}

namespace {

constexpr double integral_tolerance = 1e-6;

class Search {
 public:
  Search(const TeamProblem& p, std::uint64_t max_bodies, prover::Budget& budget, TeamLp& lp)
      : p_(p), max_bodies_(max_bodies), budget_(budget), lp_(lp), pricer_(p) {
    best_.cost = p.no_team_cost;
  }

  // The previous least team less one body of some type, its agents where they were and then repaired:
  // each is a few evaluations of the measure, no search.
  void seed(const LeastTeam& previous) {
    if (previous.team.empty() || previous.installation.empty()) return;
    for (std::size_t r = 0; r < previous.team.size(); ++r) {
      if (previous.team[r] == 0) continue;
      Team t = previous.team;
      --t[r];
      if (!admissible(t) || !calc::assignment_shape_ok(p_.base, previous.installation)) continue;
      // The agents of the body left out move to other covers where that costs less (TeamPricer::improve).
      calc::Assignment x = previous.installation;
      if (!improves(t, p_.robot_cost(t) + pricer_.improve(t, x))) continue;
      const calc::CoveringProblem problem = problem_with_team(p_, t);
      const calc::DenseCovering dense(p_.weighted, problem, calc::Measure{});
      offer(t, problem, dense, x);
    }
  }

  LeastTeam run() {
    TeamRegion region = full_region(p_);
    best_.tree = node(region, 0);
    best_.max_bodies = max_bodies_;
    best_.threshold = best_.cost;
    best_.lower_bound = open_bound(best_.tree, best_.threshold);
    const bool open = best_.lower_bound < best_.threshold || budget_.exhausted;
    if (open) best_.status = LeastTeam::Status::budget;
    else best_.status = best_.cost < p_.no_team_cost ? LeastTeam::Status::found : LeastTeam::Status::none;
    best_.nodes = nodes_;
    return std::move(best_);
  }

 private:
  bool admissible(const Team& t) const {
    const std::uint64_t b = TeamProblem::bodies(t);
    return b >= p_.min_bodies && b <= max_bodies_;
  }

  // A team with a complete assignment of A's agents to covers is a serving team at its robots' cost plus
  // the assignment's additions: an incumbent, whether or not those additions are the team's least.
  void offer(const Team& t, const calc::CoveringProblem& problem, const calc::DenseCovering& dense,
             const calc::Assignment& x) {
    if (!admissible(t) || !calc::assignment_shape_ok(problem, x)) return;
    const std::uint64_t cost = p_.robot_cost(t) + dense.value(x);
    if (!improves(t, cost)) return;
    best_.cost = cost;
    best_.team = t;
    best_.additions = calc::additions_needed(problem, x);
    best_.installation = x;
  }

  bool improves(const Team& t, std::uint64_t cost) const {
    return cost < best_.cost || (cost == best_.cost && best_.cost < p_.no_team_cost &&
                                 TeamProblem::bodies(t) < TeamProblem::bodies(best_.team));
  }

  // The LP's body counts rounded up (more supply, the likelier to serve), put within the region and the
  // body bounds, cheapest robots added first and dearest removed first; its agents on the LP's covers,
  // rounded. No search: the price of an incumbent is one evaluation of the measure.
  void round_incumbent(const TeamRegion& region, const TeamLpSolution& lp) {
    Team t(region.size());
    for (std::size_t r = 0; r < region.size(); ++r) {
      const auto v = static_cast<std::uint64_t>(std::ceil(std::max(0.0, lp.bodies[r] - integral_tolerance)));
      t[r] = std::clamp(v, region[r].lo, region[r].hi);
    }
    std::vector<std::size_t> order(region.size());
    for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return p_.types[a].cost < p_.types[b].cost; });
    std::uint64_t total = TeamProblem::bodies(t);
    for (std::size_t r : order) {
      while (total < p_.min_bodies && t[r] < region[r].hi) ++t[r], ++total;
    }
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      while (total > max_bodies_ && t[*it] > region[*it].lo) --t[*it], --total;
    }
    if (!admissible(t)) return;
    // The team's covering problem has A's groups (only what is available differs): the rounding and a
    // first price need only the base problem; the team's own problem prices a candidate that improves.
    const calc::PartialAssignment nothing_decided(p_.base.groups.size());
    calc::Assignment x = prover::round_to_assignment(p_.base, nothing_decided, lp.covers);
    if (!calc::assignment_shape_ok(p_.base, x)) return;
    // Rounded covers often waste where demands have several providers: repaired by descent first (a
    // better incumbent sooner closes more of the tree at the prices).
    if (!improves(t, p_.robot_cost(t) + pricer_.improve(t, x))) return;
    const calc::CoveringProblem problem = problem_with_team(p_, t);
    const calc::DenseCovering dense(p_.weighted, problem, calc::Measure{});
    offer(t, problem, dense, x);
  }

  // The LP's team when its body counts are whole and its rounded covers missed: the splits over the
  // widest ranges at the LP's values would lead to exactly this team, one type at a time, and ask there
  // what a fixed leaf asks. Asked here, and only "does it reach the node's bound?" (nothing here costs
  // less), a team that does closes the node at once.
  void probe_whole(const TeamRegion& region, const TeamLpSolution& lp, std::uint64_t bound) {
    Team t(region.size());
    for (std::size_t r = 0; r < region.size(); ++r) {
      const double v = std::round(lp.bodies[r]);
      if (std::abs(lp.bodies[r] - v) > integral_tolerance) return;
      t[r] = std::clamp(static_cast<std::uint64_t>(std::max(0.0, v)), region[r].lo, region[r].hi);
    }
    if (!admissible(t) || !probed_.insert(t).second) return;  // a child keeping the LP's team: asked already
    const std::uint64_t robots = p_.robot_cost(t);
    if (robots > bound) return;
    const calc::CoveringProblem problem = problem_with_team(p_, t);
    const calc::DenseCovering dense(p_.weighted, problem, calc::Measure{});
    const prover::LowerBoundProof proof = prover::prove_lower_bound(dense, bound - robots + 1, budget_);
    if (proof.status == prover::LowerBoundProof::Status::counterexample) offer(t, problem, dense, proof.counterexample);
  }

  TeamNode leaf(TeamNode::Kind kind, std::uint64_t bound, const std::array<calc::ResourceCounts, 2>& prices = {}) {
    TeamNode n;
    n.kind = kind;
    n.bound = bound;
    n.prices = prices;
    return n;
  }

  // `parent`: the parent's prices, with the parts of the bound that depend on them alone.
  TeamNode node(TeamRegion& region, std::uint64_t parent_bound, const PricedTeams* parent = nullptr) {
    if (!budget_.spend()) return leaf(TeamNode::Kind::open, parent_bound);
    ++nodes_;
    // Any prices give a true bound: the parent's often close a child without solving its LP.
    if (parent && (!parent->prices()[0].empty() || !parent->prices()[1].empty())) {
      const auto inherited = parent->bound(region, p_.min_bodies, max_bodies_);
      if (!inherited) return leaf(TeamNode::Kind::priced, 0);
      if (*inherited >= best_.cost) return leaf(TeamNode::Kind::priced, *inherited, parent->prices());
    }
    // So do the last LPs' (RecentPrices): a neighbour's often closes a region the parent's leave open.
    if (const PricedTeams* recent = recent_.closing(region, p_.min_bodies, max_bodies_, best_.cost, parent)) {
      const auto b = recent->bound(region, p_.min_bodies, max_bodies_);
      return b ? leaf(TeamNode::Kind::priced, *b, recent->prices()) : leaf(TeamNode::Kind::priced, 0);
    }
    const TeamLpSolution lp = lp_.solve(region, p_.min_bodies, max_bodies_);
    std::array<calc::ResourceCounts, 2> prices;
    if (lp.solved) prices = lp.prices;
    const auto own = std::make_shared<const PricedTeams>(p_, prices);
    recent_.remember(own);
    const PricedTeams& priced = *own;
    const auto bound = priced.bound(region, p_.min_bodies, max_bodies_);
    if (!bound) return leaf(TeamNode::Kind::priced, 0);  // no admissible team here
    if (*bound >= best_.cost) return leaf(TeamNode::Kind::priced, *bound, prices);
    if (lp.solved) round_incumbent(region, lp);
    if (lp.solved && *bound < best_.cost) probe_whole(region, lp, *bound);
    if (*bound >= best_.cost) return leaf(TeamNode::Kind::priced, *bound, prices);

    // The split: the most fractional LP count, else the widest undecided range at the LP's value.
    std::size_t type = region.size();
    double worst = integral_tolerance;
    for (std::size_t r = 0; r < region.size(); ++r) {
      if (region[r].lo == region[r].hi || !lp.solved) continue;
      const double f = std::abs(lp.bodies[r] - std::round(lp.bodies[r]));
      if (f > worst) worst = f, type = r;
    }
    std::vector<calc::CountInterval> ranges;
    const calc::CountInterval range = type < region.size() ? region[type] : calc::CountInterval{};
    if (type < region.size()) {
      const auto low = static_cast<std::uint64_t>(std::floor(lp.bodies[type]));
      const bool up_first = lp.bodies[type] - static_cast<double>(low) >= 0.5;
      ranges = {{range.lo, low}, {low + 1, range.hi}};
      if (up_first) std::swap(ranges[0], ranges[1]);
    } else {
      std::uint64_t widest = 0;
      for (std::size_t r = 0; r < region.size(); ++r) {
        if (region[r].hi - region[r].lo > widest) widest = region[r].hi - region[r].lo, type = r;
      }
      if (type == region.size()) return fixed(region, *bound);
      const calc::CountInterval whole = region[type];
      const double at = lp.solved ? std::round(lp.bodies[type]) : static_cast<double>(whole.lo);
      const std::uint64_t v = std::clamp(static_cast<std::uint64_t>(std::max(0.0, at)), whole.lo, whole.hi);
      ranges.push_back({v, v});
      if (v > whole.lo) ranges.push_back({whole.lo, v - 1});
      if (v < whole.hi) ranges.push_back({v + 1, whole.hi});
    }
    const calc::CountInterval whole = region[type];
    TeamNode split;
    split.kind = TeamNode::Kind::split;
    split.type = type;
    split.bound = *bound;
    for (const calc::CountInterval& c : ranges) {
      region[type] = c;
      split.children.push_back({c, node(region, *bound, &priced)});
    }
    region[type] = whole;
    std::sort(split.children.begin(), split.children.end(),
              [](const TeamChild& a, const TeamChild& b) { return a.range.lo < b.range.lo; });
    return split;
  }

  // One team whose price bound is below the incumbent: the prover either proves that its additions cost
  // enough (the leaf's kernel tree, valid for every later, lower incumbent too) or finds cheaper ones,
  // which become the incumbent, and is asked again at the lower threshold. Never R*: only "below this?".
  TeamNode fixed(const TeamRegion& region, std::uint64_t bound) {
    Team t;
    for (const calc::CountInterval& c : region) t.push_back(c.lo);
    TeamNode n = leaf(TeamNode::Kind::fixed, bound);
    if (!admissible(t)) return n;  // the checker passes teams outside the body bounds
    const std::uint64_t robots = p_.robot_cost(t);
    const calc::CoveringProblem problem = problem_with_team(p_, t);
    const calc::DenseCovering dense(p_.weighted, problem, calc::Measure{});
    while (robots < best_.cost) {
      const std::uint64_t threshold = best_.cost - robots;
      prover::LowerBoundProof proof = prover::prove_lower_bound(dense, threshold, budget_);
      switch (proof.status) {
        case prover::LowerBoundProof::Status::proved:
          n.additions = std::move(proof.tree);
          n.additions_threshold = threshold;
          n.bound = robots + threshold;
          return n;
        case prover::LowerBoundProof::Status::counterexample:
          offer(t, problem, dense, proof.counterexample);  // strictly cheaper: the loop ends
          break;
        case prover::LowerBoundProof::Status::budget:
          n.kind = TeamNode::Kind::open;
          n.bound = std::max(bound, robots);
          return n;
      }
    }
    n.bound = robots;  // its robots alone cost as much as the incumbent
    return n;
  }

  const TeamProblem& p_;
  std::uint64_t max_bodies_;
  prover::Budget& budget_;
  TeamLp& lp_;
  TeamPricer pricer_;
  RecentPrices recent_;
  LeastTeam best_;
  std::set<Team> probed_;
  std::uint64_t nodes_ = 0;
};

}  // namespace

LeastTeam least_team(const TeamProblem& p, std::uint64_t max_bodies, prover::Budget& budget) {
  TeamLp lp(p);
  return least_team(p, max_bodies, budget, lp);
}

LeastTeam least_team(const TeamProblem& p, std::uint64_t max_bodies, prover::Budget& budget, TeamLp& lp,
                     const LeastTeam* previous) {
  Search search(p, max_bodies, budget, lp);
  if (previous) search.seed(*previous);
  return search.run();
}

}  // namespace iinv::design
