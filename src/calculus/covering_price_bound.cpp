// DenseCovering's price bound and the combined lower bound (docs/calculus.md, "The search and its bound").
#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "calculus/covering.hpp"

namespace iinv::calc {

namespace {
// Sums of prices times counts: prices and counts may come from an untrusted certificate, so they are
// added up in 128 bits, where no product of two 64-bit numbers overflows.
__extension__ using Wide = __int128;
}  // namespace

std::string DenseCovering::price_error(const ResourceCounts& prices) const {
  for (const auto& [id, numerator] : prices) {
    if (id >= type_of_.size() || type_of_[id] == static_cast<std::size_t>(-1)) {
      return fmt::format("a price for resource #{}, which no cover uses", id);
    }
    const std::size_t t = type_of_[id];
    if (static_cast<Wide>(numerator) > static_cast<Wide>(weight_[t]) * price_scale) {
      return fmt::format("a price of {}/{} for a type that costs {}", numerator, price_scale, weight_[t]);
    }
  }
  return "";
}

// The price bound (weak duality, as for the LP relaxation). Give each type t a price 0 <= y_t <= weight_t.
// Type t's term of the measure, weight_t * max(0, missing_t - extra_t), is at least
// y_t * (used_t - available_t - extra_t) (both pools together), since missing_t >= used_t - available_t.
// Summing, every completion of `partial` costs at least
//   sum over groups of (the least priced usage of the group's agents within the decided intervals)
//   - sum_t y_t * (available_t + extra_t),
// and the least priced usage of a group is exact by a greedy: every decided cover at its low end, the rest
// of the agents on the cheapest covers that still have room (an undecided cover has no limit). With the
// LP relaxation's dual prices this is the LP bound. Returns price_scale times the bound, rounded up to a
// whole measure; 0 when the prices are invalid (the kernel reports them through price_error).
std::int64_t DenseCovering::priced_bound(const PartialAssignment& partial, const ResourceCounts& prices) const {
  if (prices.empty() || !price_error(prices).empty()) return 0;
  std::vector<Wide> price(types_.size(), 0);
  for (const auto& [id, numerator] : prices) price[type_of_[id]] = static_cast<Wide>(numerator);
  Wide total = 0;
  for (std::size_t t = 0; t < price.size(); ++t) total -= price[t] * free_supply(t);
  struct Open {
    Wide price;
    std::int64_t room;
  };
  std::vector<Open> open;
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    const auto& group_covers = covers_[g];
    if (group_covers.empty()) continue;
    const std::vector<CountInterval> none;
    const auto& decided = g < partial.size() ? partial[g] : none;
    const std::size_t first_undecided = std::min(decided.size(), group_covers.size());
    auto cover_price = [&](std::size_t c) {
      Wide sum = 0;
      for (const Entry& e : group_covers[c]) sum += price[e.type] * e.count;
      return sum;
    };
    std::int64_t left = static_cast<std::int64_t>(problem_.groups[g].count);
    open.clear();
    for (std::size_t c = 0; c < first_undecided; ++c) {
      const auto lo = static_cast<std::int64_t>(decided[c].lo);
      const auto hi = static_cast<std::int64_t>(decided[c].hi);
      const Wide p = cover_price(c);
      total += p * lo;
      left -= lo;
      if (hi > lo) open.push_back({p, hi - lo});
    }
    bool any_undecided = false;
    Wide cheapest = 0;
    for (std::size_t c = first_undecided; c < group_covers.size(); ++c) {
      const Wide p = cover_price(c);
      if (!any_undecided || p < cheapest) cheapest = p, any_undecided = true;
    }
    if (left <= 0) continue;
    std::sort(open.begin(), open.end(), [](const Open& a, const Open& b) { return a.price < b.price; });
    for (const Open& o : open) {
      if (left == 0 || (any_undecided && o.price >= cheapest)) break;
      const std::int64_t n = std::min(left, o.room);
      total += o.price * n;
      left -= n;
    }
    if (left > 0 && any_undecided) total += cheapest * left;
  }
  if (total <= 0) return 0;
  const Wide whole = (total + price_scale - 1) / price_scale;  // the measure is a whole number
  return whole > std::numeric_limits<std::int64_t>::max() ? std::numeric_limits<std::int64_t>::max()
                                                          : static_cast<std::int64_t>(whole);
}

// The larger of two true bounds: the counting bound (exact when every count is fixed) and the price bound.
std::uint64_t DenseCovering::lower_bound(const PartialAssignment& partial, const ResourceCounts& prices) const {
  const std::int64_t counting = counting_bound(partial);
  return static_cast<std::uint64_t>(std::max<std::int64_t>({0, counting, priced_bound(partial, prices)}));
}

}  // namespace iinv::calc
