// DenseCovering's price bound and the combined lower bound (docs/calculus.md, "The search and its bound").
#include <algorithm>
#include <limits>

#include "calculus/covering.hpp"

namespace iinv::calc {

// The price bound (weak duality, as for the LP relaxation). Give each type t a price 0 <= y_t <= weight_t.
// Type t's term of the measure, weight_t * max(0, missing_t - extra_t), is at least
// y_t * (used_t - available_t - extra_t) (both pools together), since missing_t >= used_t - available_t.
// Summing, every completion of `partial` costs at least
//   sum over groups of (the least priced usage of the group's agents within the decided intervals)
//   - sum_t y_t * (available_t + extra_t),
// and the least priced usage of a group is exact by a greedy: every decided cover at its low end, the rest
// of the agents on the cheapest covers that still have room (an undecided cover has no limit). Any prices
// give a true bound; `units`, when asked, receives the usage (per pool) of that greedy's assignment, which
// completes `partial`.
std::int64_t DenseCovering::priced(const PartialAssignment& partial, const std::vector<std::int64_t>& price,
                                   std::vector<std::array<std::int64_t, 2>>* units) const {
  std::int64_t total = 0;
  for (std::size_t t = 0; t < price.size(); ++t) total -= price[t] * (available_[t][0] + available_[t][1] + extra_[t]);
  if (units) units->assign(price.size(), {0, 0});
  struct Open {
    std::int64_t price;
    std::int64_t room;
    std::size_t cover;
  };
  std::vector<Open> open;
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    const auto& group_covers = covers_[g];
    if (group_covers.empty()) continue;
    const std::vector<CountInterval> none;
    const auto& decided = g < partial.size() ? partial[g] : none;
    const std::size_t first_undecided = std::min(decided.size(), group_covers.size());
    auto cover_price = [&](std::size_t c) {
      std::int64_t sum = 0;
      for (const Entry& e : group_covers[c]) sum += price[e.type] * e.count;
      return sum;
    };
    auto take = [&](std::size_t c, std::int64_t agents) {
      if (!units || agents == 0) return;
      for (const Entry& e : group_covers[c]) (*units)[e.type][problem_.groups[g].pool] += e.count * agents;
    };
    std::int64_t left = static_cast<std::int64_t>(problem_.groups[g].count);
    open.clear();
    for (std::size_t c = 0; c < first_undecided; ++c) {
      const auto lo = static_cast<std::int64_t>(decided[c].lo);
      const auto hi = static_cast<std::int64_t>(decided[c].hi);
      const std::int64_t p = cover_price(c);
      total += p * lo;
      take(c, lo);
      left -= lo;
      if (hi > lo) open.push_back({p, hi - lo, c});
    }
    std::size_t cheapest = group_covers.size();
    std::int64_t cheapest_price = std::numeric_limits<std::int64_t>::max();
    for (std::size_t c = first_undecided; c < group_covers.size(); ++c) {
      const std::int64_t p = cover_price(c);
      if (p < cheapest_price) cheapest_price = p, cheapest = c;
    }
    if (left <= 0) continue;
    std::sort(open.begin(), open.end(), [](const Open& a, const Open& b) {
      return a.price != b.price ? a.price < b.price : a.cover < b.cover;
    });
    for (const Open& o : open) {
      if (left == 0 || o.price >= cheapest_price) break;
      const std::int64_t n = std::min(left, o.room);
      total += o.price * n;
      take(o.cover, n);
      left -= n;
    }
    if (left > 0 && cheapest < group_covers.size()) {
      total += cheapest_price * left;
      take(cheapest, left);
    }
  }
  return total;
}

// Prices are kept in 1/price_scale steps (integers, so the bound is exact and the kernel recomputes the same
// value); `priced` then returns price_scale times the bound. They are raised by a projected subgradient
// ascent with Polyak's step: the greedy's usage minus the supply is the direction (a type used more than
// there is gets dearer), and the step aims at the best upper bound seen, the measure of the greedy's own
// assignments; the aim is halved when it stops paying. Deterministic, and any prices it ends at (the best
// seen, left in `price`) give a true bound.
std::int64_t DenseCovering::price_bound(const PartialAssignment& partial, std::vector<std::int64_t>& price,
                                        int iterations) const {
  std::vector<std::array<std::int64_t, 2>> used;
  std::vector<std::int64_t> best_price = price;
  std::int64_t value = priced(partial, price, &used);
  std::int64_t best = value;
  std::int64_t upper = measure_of(used) * price_scale;
  std::int64_t aim_num = 1, aim_den = 1;  // the step's factor, halved after a few steps without progress
  int idle = 0;
  for (int i = 0; i < iterations && best < upper; ++i) {
    std::int64_t norm = 0;
    std::vector<std::int64_t> g(price.size(), 0);
    for (std::size_t t = 0; t < price.size(); ++t) {
      g[t] = used[t][0] + used[t][1] - (available_[t][0] + available_[t][1] + extra_[t]);
      if ((g[t] > 0 && price[t] == weight_[t] * price_scale) || (g[t] < 0 && price[t] == 0)) g[t] = 0;
      norm += g[t] * g[t];
    }
    if (norm == 0) break;  // no price can move: these prices are optimal
    const std::int64_t gap = (upper - value) * aim_num / aim_den;
    for (std::size_t t = 0; t < price.size(); ++t) {
      price[t] = std::clamp<std::int64_t>(price[t] + gap * g[t] / norm, 0, weight_[t] * price_scale);
    }
    value = priced(partial, price, &used);
    upper = std::min(upper, measure_of(used) * price_scale);
    if (value > best) {
      best = value;
      best_price = price;
      idle = 0;
    } else if (++idle >= 4) {
      aim_den *= 2;
      idle = 0;
      if (gap == 0) break;
    }
  }
  price = best_price;
  return best;
}

// The larger of two true bounds: the counting bound (exact when every count is fixed) and the price bound.
std::uint64_t DenseCovering::lower_bound(const PartialAssignment& partial) const {
  const std::int64_t counting = counting_bound(partial);
  std::vector<std::int64_t> price = root_price_;
  if (price.empty()) return static_cast<std::uint64_t>(std::max<std::int64_t>(0, counting));
  const std::int64_t scaled = price_bound(partial, price, node_iterations);
  const std::int64_t priced_bound = scaled <= 0 ? 0 : (scaled + price_scale - 1) / price_scale;  // the measure is whole
  return static_cast<std::uint64_t>(std::max<std::int64_t>({0, counting, priced_bound}));
}

}  // namespace iinv::calc
