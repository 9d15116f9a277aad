// A cheap source of prices for the price bound: a projected subgradient ascent (docs/calculus.md). The
// prover uses it on problems too small to repay setting up an LP; the kernel never runs it, since any
// prices give a true bound and the certificate carries the ones found.
#include <algorithm>
#include <limits>

#include "calculus/covering.hpp"

namespace iinv::calc {

// Prices stay whole numerators over price_scale. They are raised along the greedy's usage minus the
// supply (a type used more than there is gets dearer) with Polyak's step, aimed at the best upper bound
// seen, the measure of the greedy's own assignments; the aim is halved when it stops paying.
// Deterministic; returns the best prices seen.
ResourceCounts DenseCovering::ascent_prices(const PartialAssignment& partial, const ResourceCounts& start,
                                            int iterations) const {
  std::vector<std::int64_t> price(types_.size(), 0);
  if (price_error(start).empty()) {
    for (const auto& [id, numerator] : start) price[*type_of(id)] = static_cast<std::int64_t>(numerator);
  }
  std::vector<std::array<std::int64_t, 2>> used;
  std::vector<std::int64_t> best_price = price;
  std::int64_t value = priced_dense(partial, price, &used);
  std::int64_t best = value;
  std::int64_t upper = measure_of(used) * price_scale;
  std::int64_t aim_num = 1, aim_den = 1;  // the step's factor, halved after a few steps without progress
  int idle = 0;
  for (int i = 0; i < iterations && best < upper; ++i) {
    std::int64_t norm = 0;
    std::vector<std::int64_t> g(price.size(), 0);
    for (std::size_t t = 0; t < price.size(); ++t) {
      g[t] = used[t][0] + used[t][1] - free_supply(t);
      if ((g[t] > 0 && price[t] == price_limit(t)) || (g[t] < 0 && price[t] == 0)) g[t] = 0;
      norm += g[t] * g[t];
    }
    if (norm == 0) break;  // no price can move: these prices are optimal
    const std::int64_t gap = (upper - value) * aim_num / aim_den;
    for (std::size_t t = 0; t < price.size(); ++t) {
      price[t] = std::clamp<std::int64_t>(price[t] + gap * g[t] / norm, 0, price_limit(t));
    }
    value = priced_dense(partial, price, &used);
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
  ResourceCounts out;
  for (std::size_t t = 0; t < best_price.size(); ++t) {
    if (best_price[t] > 0) out[types_[t]] = static_cast<std::uint64_t>(best_price[t]);
  }
  return out;
}

}  // namespace iinv::calc
