#include "prover/cover_generation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <ClpSimplex.hpp>

#include "prover/lp_relaxation.hpp"

namespace iinv::prover {

namespace {

// Adds `cover` to a group's sorted list; false when it is there already.
bool add_cover(calc::DemandGroup& g, const calc::Cover& cover) {
  auto it = std::lower_bound(g.covers.begin(), g.covers.end(), cover);
  if (it != g.covers.end() && *it == cover) return false;
  g.covers.insert(it, cover);
  return true;
}

// Rounds of pricing and listing before the lists count as too long to finish: each round adds a cover.
constexpr int most_rounds = 400;

// Shares of a group's shared demands for the priced walk: the duals of its set-cover LP at `prices`
// (minimise the servers' prices, every demand served at least once), solved by CLP, rounded down to
// numerators and lowered where rounding left a server's shares above its price, so the kernel finds them
// feasible. Any feasible shares are valid; these make the walk's bound the LP's at its root.
calc::ResourceCounts set_cover_shares(const calc::ResourceTable& resources, const calc::Demand& demand,
                                      const calc::CoverPrices& prices) {
  std::vector<calc::ResourceId> shared;
  for (const auto& [id, n] : demand.units) {
    if (n > 0 && !resources[id].exclusive) shared.push_back(id);
  }
  std::map<calc::ResourceId, std::vector<int>> rows_of;  // server -> rows of the demands it serves
  for (std::size_t d = 0; d < shared.size(); ++d) {
    for (calc::ResourceId s : resources.servers_of(shared[d])) {
      if (!resources[s].exclusive && resources[s].kind != calc::Kind::mechanics)
        rows_of[s].push_back(static_cast<int>(d));
    }
  }
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> rows;
  std::vector<double> values, lower, upper, cost;
  std::vector<std::int64_t> price;
  for (const auto& [s, served] : rows_of) {
    for (int r : served) rows.push_back(r), values.push_back(1.0);
    starts.push_back(static_cast<CoinBigIndex>(rows.size()));
    lower.push_back(0);
    upper.push_back(COIN_DBL_MAX);
    auto it = prices.find(s);
    price.push_back(it == prices.end() ? 0 : static_cast<std::int64_t>(it->second));
    cost.push_back(static_cast<double>(price.back()) / static_cast<double>(calc::price_scale));
  }
  const std::vector<double> row_lower(shared.size(), 1.0), row_upper(shared.size(), COIN_DBL_MAX);
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(static_cast<int>(rows_of.size()), static_cast<int>(shared.size()), starts.data(), rows.data(),
                    values.data(), lower.data(), upper.data(), cost.data(), row_lower.data(), row_upper.data());
  model.dual();
  calc::ResourceCounts out;
  if (!model.isProvenOptimal()) return out;
  const double* dual = model.dualRowSolution();
  std::vector<std::int64_t> share(shared.size(), 0);
  for (std::size_t d = 0; d < shared.size(); ++d) {
    share[d] =
        static_cast<std::int64_t>(std::floor(std::clamp(dual[d], 0.0, 1e12) * static_cast<double>(calc::price_scale)));
    share[d] = std::min<std::int64_t>(share[d], calc::largest_price);
  }
  std::size_t column = 0;
  for (const auto& [s, served] : rows_of) {
    std::int64_t sum = 0;
    for (int r : served) sum += share[r];
    for (int r : served) {
      if (sum <= price[column]) break;
      const std::int64_t cut = std::min(share[r], sum - price[column]);
      share[r] -= cut;
      sum -= cut;
    }
    ++column;
  }
  for (std::size_t d = 0; d < shared.size(); ++d) {
    if (share[d] > 0) out[shared[d]] = static_cast<std::uint64_t>(share[d]);
  }
  return out;
}

}  // namespace

// Steps of the walk for a list's first cover.
constexpr std::uint64_t start_steps = 100'000;

void start_incomplete_lists(const calc::ResourceTable& resources, calc::CoveringProblem& problem) {
  for (calc::DemandGroup& g : problem.groups) {
    if (g.all_listed) continue;
    calc::CoverPrices cost;
    for (const auto& [id, n] : g.demand.units) {
      for (calc::ResourceId s : resources.servers_of(id)) {
        cost[s] = static_cast<std::uint64_t>(
            std::min<std::uint64_t>(resources[s].cost, calc::largest_price / calc::price_scale) * calc::price_scale);
      }
    }
    // With the set-cover LP's shares the walk's bound starts at the LP's; its steps are capped since any
    // cover will do as a start (the best found then).
    std::optional<calc::Cover> least =
        calc::least_priced_cover(resources, g.demand, cost, set_cover_shares(resources, g.demand, cost), start_steps);
    if (least) g.covers = {*least};
    else g.covers.resize(std::min<std::size_t>(g.covers.size(), 1));  // the enumeration's first: still a cover
  }
}

// Prices for the servers of incomplete groups that nothing makes free (no instance of B, none in the
// measure's extra): their weight. Every instance of one is bought, so the weight is what it costs; the LP's
// dual may be anything from 0 up when the LP's own counts leave it unused (and there is no dual at all for
// a resource no listed cover names), and a low one makes every cover through it look cheap, so that far
// too many covers would have to be listed. Any prices within the weights are valid.
void price_unfree(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                  const calc::Measure& measure, calc::CoverPrices& prices) {
  for (const calc::DemandGroup& g : problem.groups) {
    if (g.all_listed) continue;
    for (const auto& [id, n] : g.demand.units) {
      for (calc::ResourceId s : resources.servers_of(id)) {
        if (resources[s].kind == calc::Kind::mechanics) continue;
        if (measure.extra.count(s) || problem.available[calc::on_body].count(s) ||
            problem.available[calc::off_board].count(s)) {
          continue;
        }
        const std::uint64_t weight = measure.unit_weights ? 1 : resources[s].cost;
        prices[s] = static_cast<std::uint64_t>(
            std::min<std::uint64_t>(weight, calc::largest_price / calc::price_scale) * calc::price_scale);
      }
    }
  }
}

// `evidence` with the resources that are free (B's instances or the measure's extra) priced at 0, and the
// shares found again for the lower prices.
calc::LeftOutEvidence free_at_zero(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                                   const calc::Measure& measure, calc::LeftOutEvidence evidence) {
  calc::CoverPrices kept;
  for (const auto& [id, y] : evidence.prices) {
    const bool free = measure.extra.count(id) || problem.available[calc::on_body].count(id) ||
                      problem.available[calc::off_board].count(id);
    if (!free) kept[id] = y;
  }
  evidence.prices = std::move(kept);
  for (std::size_t i = 0; i < problem.groups.size(); ++i) {
    if (!problem.groups[i].all_listed)
      evidence.shares[i] = set_cover_shares(resources, problem.groups[i].demand, evidence.prices);
  }
  return evidence;
}

// Adds to each incomplete list the least cover at the weights (B's and the extra's instances free), which
// the walk finds exactly; true when some list grew. The LP's prices may leave a wide gap between the LP's
// bound and the least over the listed covers, and every cover inside that gap would have to be listed: the
// cover an agent would take alone narrows it, since the search over the lists then finds a least cost close
// to the true one. Asked only once the band holds too many covers: on most problems pricing suffices.
bool add_least_at_weights(const calc::ResourceTable& resources, calc::CoveringProblem& problem,
                          const calc::Measure& measure) {
  calc::CoverPrices weights;
  price_unfree(resources, problem, measure, weights);
  bool grew = false;
  for (calc::DemandGroup& g : problem.groups) {
    if (g.all_listed) continue;
    const calc::ResourceCounts shares = set_cover_shares(resources, g.demand, weights);
    const std::optional<calc::Cover> alone = calc::least_priced_cover(resources, g.demand, weights, shares);
    if (alone) grew = add_cover(g, *alone) || grew;
  }
  return grew;
}

// Steps of the walk that looks for a cheaper cover to add (column generation's pricing): its answer only
// improves the prices, so a cover cheaper than the listed ones found within them is enough.
constexpr std::uint64_t pricing_steps = 20'000;

// Column generation, then listing. The LP over the listed covers gives prices (row duals, and
// price_unfree's weights for what nothing makes free). A cover cheaper at those prices than every listed one of
// its group would improve the LP: it is added and the LP solved again. Once none is found, the covers
// that could still bring an assignment below the threshold (calc::covers_left_out) are added until there
// are none; the prices and the groups' set-cover shares leave the rest out.
LeftOutPrices list_enough_covers(const calc::ResourceTable& resources, calc::CoveringProblem& problem,
                                 const calc::Measure& measure, std::uint64_t threshold) {
  LeftOutPrices out;
  for (int round = 0; round < most_rounds; ++round) {
    calc::LeftOutEvidence evidence;
    {
      const calc::DenseCovering dense(resources, problem, measure);
      LpRelaxation lp(dense);
      LpSolution s = lp.solve(calc::PartialAssignment(problem.groups.size()));
      if (s.solved) evidence.prices = std::move(s.prices);
    }
    price_unfree(resources, problem, measure, evidence.prices);
    evidence.shares.resize(problem.groups.size());
    bool added = false;
    for (std::size_t i = 0; i < problem.groups.size(); ++i) {
      calc::DemandGroup& g = problem.groups[i];
      if (g.all_listed) continue;
      evidence.shares[i] = set_cover_shares(resources, g.demand, evidence.prices);
      // Only a cover cheaper than every listed one improves the LP: the walk cuts at the cheapest listed.
      calc::WidePrice listed = std::numeric_limits<calc::WidePrice>::max();
      for (const calc::Cover& c : g.covers) listed = std::min(listed, calc::cover_price(c, evidence.prices));
      const std::optional<calc::Cover> cheapest = calc::least_priced_cover(
          resources, g.demand, evidence.prices, evidence.shares[i], pricing_steps, nullptr, listed);
      if (cheapest && calc::cover_price(*cheapest, evidence.prices) < listed) added = add_cover(g, *cheapest) || added;
    }
    if (added) {
      out.grew = true;
      continue;
    }
    calc::LeftOut left = calc::covers_left_out(resources, problem, measure, threshold, evidence);
    if (left.capped) {
      // A dual on a resource B has (or the extra holds) may sit anywhere in its range when the listed covers
      // use just what is free, and a high one widens the band of covers to list by its whole value. The
      // same prices with those resources at 0 are valid too, and often list far fewer.
      evidence = free_at_zero(resources, problem, measure, std::move(evidence));
      left = calc::covers_left_out(resources, problem, measure, threshold, evidence);
    }
    if (left.capped && !out.grew && add_least_at_weights(resources, problem, measure)) {
      out.grew = true;
    }
    if (left.capped) {
      // Covers added in this call may bring the search's least below the threshold, which narrows the
      // band of covers to list: the caller searches again before this counts as too many.
      out.capped = !out.grew;
      return out;
    }
    if (left.missing.empty()) {
      out.evidence = std::move(evidence);
      return out;
    }
    for (const auto& [g, c] : left.missing) add_cover(problem.groups[g], c);
    out.grew = true;
  }
  out.capped = true;
  return out;
}

}  // namespace iinv::prover
