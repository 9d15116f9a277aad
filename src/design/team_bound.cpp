#include "design/team_bound.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace iinv::design {

namespace {

using Wide = PricedTeams::Wide;

// Prices by resource id, zero where none is given: the bound prices every cover of A and every robot type,
// and looking each entry up in the sparse prices was most of its time on labs with many covers.
std::vector<Wide> dense_prices(const TeamProblem& p, const calc::ResourceCounts& prices) {
  std::vector<Wide> out(p.weighted.size(), 0);
  for (const auto& [id, numerator] : prices) {
    if (id < out.size()) out[id] = static_cast<Wide>(numerator);
  }
  return out;
}

Wide priced(const std::vector<Wide>& prices, const calc::ResourceCounts& counts) {
  Wide sum = 0;
  for (const auto& [id, n] : counts) {
    if (id < prices.size()) sum += prices[id] * static_cast<Wide>(n);
  }
  return sum;
}

}  // namespace

std::string team_price_error(const TeamProblem& p, const std::array<calc::ResourceCounts, 2>& prices) {
  for (const calc::ResourceCounts& pool : prices) {
    for (const auto& [id, numerator] : pool) {
      if (id >= p.weighted.size()) return "a price names no resource";
      const Wide limit = static_cast<Wide>(p.weighted[id].cost) * calc::price_scale;
      if (static_cast<Wide>(numerator) > limit) return "the price of '" + p.weighted[id].name + "' exceeds its weight";
    }
  }
  return "";
}

std::optional<std::uint64_t> team_price_bound(const TeamProblem& p, const TeamRegion& region, std::uint64_t max_bodies,
                                              const std::array<calc::ResourceCounts, 2>& prices) {
  return team_price_bound(p, region, p.min_bodies, max_bodies, prices);
}

std::optional<std::uint64_t> team_price_bound(const TeamProblem& p, const TeamRegion& region, std::uint64_t min_bodies,
                                              std::uint64_t max_bodies,
                                              const std::array<calc::ResourceCounts, 2>& prices) {
  return PricedTeams(p, prices).bound(region, min_bodies, max_bodies);
}

PricedTeams::PricedTeams(const TeamProblem& p, const std::array<calc::ResourceCounts, 2>& prices) : prices_(prices) {
  const std::array<std::vector<Wide>, 2> price = {dense_prices(p, prices[0]), dense_prices(p, prices[1])};
  // A's side: each group's agents at their cheapest cover.
  for (const calc::DemandGroup& g : p.base.groups) {
    Wide cheapest = -1;
    for (const calc::Cover& c : g.covers) {
      const Wide v = priced(price[static_cast<std::size_t>(g.pool)], c);
      if (cheapest < 0 || v < cheapest) cheapest = v;
    }
    if (cheapest > 0) demand_ += cheapest * static_cast<Wide>(g.count);
  }
  for (std::size_t r = 0; r < p.types.size(); ++r) {
    const Wide rc =
        static_cast<Wide>(p.types[r].cost) * calc::price_scale - priced(price[calc::on_body], p.types[r].supply);
    reduced_.emplace_back(rc, r);
  }
  std::sort(reduced_.begin(), reduced_.end());
}

std::optional<std::uint64_t> PricedTeams::bound(const TeamRegion& region, std::uint64_t min_bodies,
                                                std::uint64_t max_bodies) const {
  // The team's side: a linear program over a box and one cardinality row, solved exactly by taking bodies
  // in order of reduced cost (the row is totally unimodular).
  Wide value = demand_;
  std::uint64_t low_total = 0;
  std::uint64_t high_total = 0;
  for (const auto& [rc, r] : reduced_) {
    value += rc * static_cast<Wide>(region[r].lo);
    low_total += region[r].lo;
    high_total += region[r].hi;
  }
  const std::uint64_t lowest = min_bodies;
  if (low_total > max_bodies || high_total < lowest || lowest > max_bodies) return std::nullopt;
  std::uint64_t total = low_total;
  for (const auto& [rc, r] : reduced_) {
    const std::uint64_t room = region[r].hi - region[r].lo;
    // Bodies of negative reduced cost pay for themselves up to the body bound; the rest only up to the
    // one-body-per-agent minimum. Sorted by reduced cost, so the cheapest fill the minimum.
    const std::uint64_t need = total < lowest ? lowest - total : 0;
    const std::uint64_t want = rc < 0 ? max_bodies - total : need;
    const std::uint64_t take = std::min(room, std::max(need, want));
    value += rc * static_cast<Wide>(take);
    total += take;
  }
  if (value <= 0) return 0;
  const Wide rounded = (value + calc::price_scale - 1) / calc::price_scale;
  return static_cast<std::uint64_t>(std::min<Wide>(rounded, static_cast<Wide>(UINT64_MAX)));
}

void RecentPrices::remember(std::shared_ptr<const PricedTeams> priced) {
  if (kept_.size() == kept) kept_.pop_front();
  kept_.push_back(std::move(priced));
}

const PricedTeams* RecentPrices::closing(const TeamRegion& region, std::uint64_t min_bodies, std::uint64_t max_bodies,
                                         std::uint64_t at_least, const PricedTeams* skip) const {
  for (const std::shared_ptr<const PricedTeams>& priced : kept_) {
    if (priced.get() == skip || (priced->prices()[0].empty() && priced->prices()[1].empty())) continue;
    const auto bound = priced->bound(region, min_bodies, max_bodies);
    if (!bound || *bound >= at_least) return priced.get();
  }
  return nullptr;
}

}  // namespace iinv::design
