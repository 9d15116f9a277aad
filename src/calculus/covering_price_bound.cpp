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

// The price bound is price_scale times a measure, which is a whole number.
std::int64_t rounded_up(std::int64_t total) {
  if (total <= 0) return 0;
  return total / price_scale + (total % price_scale != 0);
}
}  // namespace

std::string DenseCovering::price_error(const ResourceCounts& prices) const {
  for (const auto& [id, numerator] : prices) {
    const std::optional<std::size_t> t = type_of(id);
    if (!t) {
      return fmt::format("a price for resource #{}, which no cover uses", id);
    }
    // Also keeps every price within 64 bits, so the sums below cannot overflow 128.
    if (numerator > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) ||
        static_cast<Wide>(numerator) > static_cast<Wide>(weight_[*t]) * price_scale) {
      return fmt::format("a price of {}/{} for a type that costs {}", numerator, price_scale, weight_[*t]);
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
// LP relaxation's dual prices this is the LP bound. The value is price_scale times the bound, not rounded;
// `units`, when asked, receives the usage (per pool) of the greedy's assignment, which completes `partial`.
std::int64_t DenseCovering::priced_dense(const PartialAssignment& partial, const std::vector<std::int64_t>& price,
                                         std::vector<std::array<std::int64_t, 2>>* units) const {
  PriceTable table;
  fill_table(price, table);
  return priced_dense(partial, table, units);
}

void DenseCovering::fill_table(const std::vector<std::int64_t>& price, PriceTable& table) const {
  table.supply_ = 0;
  for (std::size_t t = 0; t < price.size(); ++t) table.supply_ += static_cast<Wide>(price[t]) * free_supply(t);
  table.cover_.assign(covers_.size(), {});
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    table.cover_[g].reserve(covers_[g].size());
    for (const auto& cover : covers_[g]) {
      Wide sum = 0;
      for (const Entry& e : cover) sum += static_cast<Wide>(price[e.type]) * e.count;
      table.cover_[g].push_back(sum);
    }
  }
}

std::int64_t DenseCovering::priced_dense(const PartialAssignment& partial, const PriceTable& table,
                                         std::vector<std::array<std::int64_t, 2>>* units) const {
  Wide total = -table.supply_;
  if (units) units->assign(types_.size(), {0, 0});
  struct Open {
    Wide price;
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
    const std::vector<Wide>& cover_price = table.cover_[g];
    auto take = [&](std::size_t c, std::int64_t agents) {
      if (!units || agents == 0) return;
      for (const Entry& e : group_covers[c]) (*units)[e.type][problem_.groups[g].pool] += e.count * agents;
    };
    std::int64_t left = static_cast<std::int64_t>(problem_.groups[g].count);
    open.clear();
    for (std::size_t c = 0; c < first_undecided; ++c) {
      const auto lo = static_cast<std::int64_t>(decided[c].lo);
      const auto hi = static_cast<std::int64_t>(decided[c].hi);
      const Wide p = cover_price[c];
      total += p * lo;
      take(c, lo);
      left -= lo;
      if (hi > lo) open.push_back({p, hi - lo, c});
    }
    std::size_t cheapest = group_covers.size();
    Wide cheapest_price = 0;
    for (std::size_t c = first_undecided; c < group_covers.size(); ++c) {
      const Wide p = cover_price[c];
      if (cheapest == group_covers.size() || p < cheapest_price) cheapest_price = p, cheapest = c;
    }
    if (left <= 0) continue;
    std::sort(open.begin(), open.end(),
              [](const Open& a, const Open& b) { return a.price != b.price ? a.price < b.price : a.cover < b.cover; });
    for (const Open& o : open) {
      if (left == 0 || (cheapest < group_covers.size() && o.price >= cheapest_price)) break;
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
  constexpr auto most = std::numeric_limits<std::int64_t>::max();
  return total > most ? most : total < -most ? -most : static_cast<std::int64_t>(total);
}

// Checked prices by resource, as a certificate states them: the bound rounded up to a whole measure, or 0
// for prices the kernel refuses (price_error names why).
std::int64_t DenseCovering::priced_bound(const PartialAssignment& partial, const ResourceCounts& prices) const {
  if (prices.empty() || !price_error(prices).empty()) return 0;
  std::vector<std::int64_t> price(types_.size(), 0);
  for (const auto& [id, numerator] : prices) price[*type_of(id)] = static_cast<std::int64_t>(numerator);
  return rounded_up(priced_dense(partial, price, nullptr));
}

DenseCovering::PriceTable DenseCovering::price_table(const ResourceCounts& prices) const {
  PriceTable table;
  table.prices_ = prices;
  table.usable_ = !prices.empty() && price_error(prices).empty();
  if (!table.usable_) return table;
  std::vector<std::int64_t> price(types_.size(), 0);
  for (const auto& [id, numerator] : prices) price[*type_of(id)] = static_cast<std::int64_t>(numerator);
  fill_table(price, table);
  return table;
}

std::uint64_t DenseCovering::price_bound(const PartialAssignment& partial, const PriceTable& table) const {
  if (!table.usable_) return 0;
  return static_cast<std::uint64_t>(rounded_up(priced_dense(partial, table, nullptr)));
}

// The larger of two true bounds: the counting bound (exact when every count is fixed) and the price bound.
std::uint64_t DenseCovering::lower_bound(const PartialAssignment& partial, const ResourceCounts& prices) const {
  const std::int64_t counting = counting_bound(partial);
  return static_cast<std::uint64_t>(std::max<std::int64_t>({0, counting, priced_bound(partial, prices)}));
}

std::uint64_t DenseCovering::price_bound(const PartialAssignment& partial, const ResourceCounts& prices) const {
  return static_cast<std::uint64_t>(std::max<std::int64_t>(0, priced_bound(partial, prices)));
}

}  // namespace iinv::calc
