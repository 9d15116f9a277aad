#include "calculus/priced_covers.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "calculus/hitting_space.hpp"

namespace iinv::calc {

WidePrice cover_price(const Cover& cover, const CoverPrices& prices) {
  WidePrice sum = 0;
  for (const auto& [id, n] : cover) {
    auto it = prices.find(id);
    if (it != prices.end()) sum += static_cast<WidePrice>(it->second) * n;
  }
  return sum;
}

namespace {

constexpr WidePrice no_limit = std::numeric_limits<WidePrice>::max();

// The minimal hitting sets of the shared demands by price, walked as the cover enumeration walks them
// (cover.cpp: each set reached once, a server that no longer serves a demand alone cuts its subtree),
// with a bound: a partial set is cut once its price plus a lower bound on what the unserved demands still
// cost reaches the limit. The bound gives each unserved demand the least, over its servers left, of the
// server's price divided by the number of unserved demands it serves (rounded down): a feasible dual of
// the set-cover LP of the rest (a server's shares add up to at most its price), so at most what any
// completion pays. Shares given by the prover (LeftOutEvidence) bound it too, raised at each node by dual
// ascent (rest_bound), the larger of the two counting. In `least` mode the limit drops to each set found, so the last
// one found is least.
class PricedWalk {
 public:
  PricedWalk(const ResourceTable& resources, const std::vector<ResourceId>& shared, const CoverPrices& prices,
             const ResourceCounts& shares, WidePrice below, std::size_t cap, bool least)
      : space_(resources, shared, nullptr), below_(below), cap_(cap), least_(least) {
    for (ResourceId d : shared) {
      auto it = shares.find(d);
      share_.push_back(it == shares.end() ? 0 : static_cast<WidePrice>(it->second));
    }
    std::size_t candidates = 0;
    for (std::size_t d = 0; d < space_.demand_count(); ++d) {
      for (std::size_t c : space_.servers(d)) candidates = std::max(candidates, c + 1);
    }
    std::vector<std::uint64_t> key;
    for (std::size_t c = 0; c < candidates; ++c) {
      auto it = prices.find(space_.candidate(c));
      price_.push_back(it == prices.end() ? 0 : static_cast<WidePrice>(it->second));
      key.push_back(it == prices.end() ? 0 : it->second);
    }
    space_.sort_servers_by(key);
    for (std::size_t c = 0; c < candidates; ++c) unserved_of_.push_back(space_.served_by(c).size());
    for (std::size_t c = 0; c < candidates; ++c) {
      WidePrice borne = 0;
      for (std::size_t d : space_.served_by(c)) borne += share_[d];
      shares_feasible_ = shares_feasible_ && borne <= price_[c];
    }
  }

  void run() {
    std::vector<std::size_t> chosen;
    extend(chosen, 0);
  }

  /// At most what any set costs (no_limit: some demand has no server).
  WidePrice floor() const { return rest_bound(); }

  std::vector<std::vector<ResourceId>> found;
  bool capped = false;

 private:
  // The larger of the ratio bound and dual ascent from the shares (when they are feasible: no server's
  // shares above its price, which then holds at every node, since serving a demand or forbidding a server
  // only frees slack). Ascent lets each unserved demand in turn raise its share by the least slack among
  // its servers left: a feasible dual of the set-cover LP of the rest, at least
  // the shares' sum, and deeper in the walk it gains what the served demands and the forbidden servers
  // free, which the shares fixed at the root cannot. So a walk in a wide band (B's free instances leaving
  // the prices degenerate) cuts most of its partial covers.
  WidePrice rest_bound() const {
    // A server's ratio is the same for every demand it serves, so it is worked out once per call, at the
    // first demand that asks (-1: not yet).
    ratio_.assign(price_.size(), -1);
    order_.clear();
    WidePrice sum = 0;
    for (std::size_t d = 0; d < space_.demand_count(); ++d) {
      if (space_.served(d)) continue;
      WidePrice least = no_limit;
      for (std::size_t c : space_.servers(d)) {
        if (space_.forbidden(c)) continue;
        if (ratio_[c] < 0) ratio_[c] = price_per_unserved(c);
        least = std::min(least, ratio_[c]);
      }
      if (least == no_limit) return no_limit;
      sum += least;
      order_.push_back(d);
    }
    return std::max(sum, ascent());
  }

  WidePrice shared_sum() const {
    WidePrice shared = 0;
    for (std::size_t d : order_) shared += share_[d];
    return shared;
  }

  // Ascent over order_ (the unserved demands); from the shares when they are feasible, else from 0.
  WidePrice ascent() const {
    slack_ = price_;
    if (shares_feasible_) {
      for (std::size_t d : order_)
        for (std::size_t c : space_.servers(d))
          if (!space_.forbidden(c)) slack_[c] -= share_[d];
    }
    WidePrice sum = 0;
    for (std::size_t d : order_) {
      WidePrice raise = no_limit;
      for (std::size_t c : space_.servers(d))
        if (!space_.forbidden(c)) raise = std::min(raise, slack_[c]);
      for (std::size_t c : space_.servers(d))
        if (!space_.forbidden(c)) slack_[c] -= raise;
      sum += raise + (shares_feasible_ ? share_[d] : 0);
    }
    // Shares that are not feasible bound nothing, but callers have had their sum counted: kept as it was.
    return shares_feasible_ ? sum : std::max(sum, shared_sum());
  }

  WidePrice price_per_unserved(std::size_t c) const {
    const auto unserved = static_cast<std::int64_t>(unserved_of_[c]);
    // The same quotient in 64 bits when the price fits, which is nearly always: 128-bit division is a call.
    if (price_[c] <= std::numeric_limits<std::int64_t>::max()) return static_cast<std::int64_t>(price_[c]) / unserved;
    return price_[c] / unserved;
  }

  // choose and unchoose keep unserved_of_ up to date: a demand that becomes served (or unserved again) changes
  // the count of each of its servers.
  void choose(std::size_t c) {
    for (std::size_t d : space_.served_by(c))
      if (!space_.served(d))
        for (std::size_t s : space_.servers(d)) --unserved_of_[s];
    space_.choose(c);
  }
  void unchoose(std::size_t c) {
    space_.unchoose(c);
    for (std::size_t d : space_.served_by(c))
      if (!space_.served(d))
        for (std::size_t s : space_.servers(d)) ++unserved_of_[s];
  }

  void extend(std::vector<std::size_t>& chosen, WidePrice price) {
    if (++steps_ > step_cap_) capped = true;
    if (capped) return;
    const HittingSpace::Branch next = space_.branch();
    if (next.dead) return;
    if (next.all_served) {
      if (price >= below_) return;
      std::vector<ResourceId> set = space_.chosen_set(chosen);
      found.push_back(std::move(set));
      if (least_) below_ = price;
      else if (found.size() >= cap_) capped = true;
      return;
    }
    const WidePrice rest = rest_bound();
    if (rest == no_limit || (below_ != no_limit && price + rest >= below_)) return;
    std::vector<std::size_t> forbidden_here;
    for (std::size_t c : space_.servers(next.demand)) {
      if (space_.forbidden(c)) continue;
      choose(c);
      chosen.push_back(c);
      if (space_.each_serves_alone(chosen)) extend(chosen, price + price_[c]);
      chosen.pop_back();
      unchoose(c);
      if (capped) break;
      space_.forbid(c);
      forbidden_here.push_back(c);
    }
    for (std::size_t c : forbidden_here) space_.allow(c);
  }

  HittingSpace space_;
  std::vector<WidePrice> price_;
  std::vector<std::size_t> unserved_of_;    // per server, how many of its demands no chosen server serves yet
  mutable std::vector<WidePrice> ratio_;    // rest_bound's scratch: per server, price per unserved demand
  mutable std::vector<WidePrice> slack_;    // ascent's scratch: per server, price less the shares it bears
  mutable std::vector<std::size_t> order_;  // rest_bound's scratch: the unserved demands
  bool shares_feasible_ = true;             // no server's shares of the demands it serves above its price
  std::vector<WidePrice> share_;            // per demand
  WidePrice below_;
  std::size_t cap_;
  bool least_;
  std::uint64_t steps_ = 0;

 public:
  std::uint64_t step_cap_ = cover_walk_cap;
};

struct Split {
  Cover exclusive_part;
  std::vector<ResourceId> shared;
};
Split split(const ResourceTable& resources, const Demand& demand) {
  Split s;
  for (const auto& [id, n] : demand.units) {
    if (n == 0) continue;
    if (resources[id].exclusive) s.exclusive_part[id] = n;
    else s.shared.push_back(id);
  }
  return s;
}

Cover with_shared(const Cover& exclusive_part, const std::vector<ResourceId>& set) {
  Cover c = exclusive_part;
  for (ResourceId s : set) c[s] = 1;
  return c;
}

}  // namespace

CoverList minimal_covers_below(const ResourceTable& resources, const Demand& demand, const CoverPrices& prices,
                               WidePrice below, std::size_t cap, const ResourceCounts& shares) {
  const Split s = split(resources, demand);
  const WidePrice fixed = cover_price(s.exclusive_part, prices);
  CoverList out;
  if (fixed >= below) return out;
  PricedWalk walk(resources, s.shared, prices, shares, below - fixed, cap, false);
  walk.run();
  out.capped = walk.capped;
  for (const auto& set : walk.found) out.covers.push_back(with_shared(s.exclusive_part, set));
  std::sort(out.covers.begin(), out.covers.end());
  out.covers.erase(std::unique(out.covers.begin(), out.covers.end()), out.covers.end());
  return out;
}

std::optional<Cover> least_priced_cover(const ResourceTable& resources, const Demand& demand, const CoverPrices& prices,
                                        const ResourceCounts& shares, std::uint64_t steps, bool* proved,
                                        WidePrice below) {
  const Split s = split(resources, demand);
  const WidePrice fixed = cover_price(s.exclusive_part, prices);
  if (below != no_limit && fixed >= below) {
    if (proved) *proved = true;
    return std::nullopt;
  }
  PricedWalk walk(resources, s.shared, prices, shares, below == no_limit ? no_limit : below - fixed, 1, true);
  walk.step_cap_ = steps;
  walk.run();
  if (proved) *proved = !walk.capped;
  if (walk.found.empty()) return std::nullopt;
  return with_shared(s.exclusive_part, walk.found.back());
}

WidePrice cover_price_floor(const ResourceTable& resources, const Demand& demand, const CoverPrices& prices,
                            const ResourceCounts& shares) {
  const Split s = split(resources, demand);
  const PricedWalk walk(resources, s.shared, prices, shares, no_limit, 1, false);
  const WidePrice rest = walk.floor();
  return rest == no_limit ? no_limit : cover_price(s.exclusive_part, prices) + rest;
}

std::string left_out_error(const ResourceTable& resources, const CoveringProblem& problem, const Measure& measure,
                           const LeftOutEvidence& evidence) {
  for (const auto& [id, numerator] : evidence.prices) {
    if (id >= resources.size()) return fmt::format("a left-out price for resource #{}, which does not exist", id);
    const Resource& r = resources[id];
    if (r.kind == Kind::mechanics) return fmt::format("a left-out price for mechanics {}", r.name);
    const WidePrice weight = measure.unit_weights ? 1 : r.cost;
    if (numerator > static_cast<std::uint64_t>(largest_price) ||
        static_cast<WidePrice>(numerator) > weight * price_scale) {
      return fmt::format("a left-out price of {}/{} for {}, which weighs {}", numerator, price_scale, r.name,
                         static_cast<std::uint64_t>(weight));
    }
  }
  if (evidence.shares.size() > problem.groups.size()) return "left-out shares for more groups than there are";
  for (std::size_t g = 0; g < evidence.shares.size(); ++g) {
    const ResourceCounts& shares = evidence.shares[g];
    if (shares.empty()) continue;
    const Split s = split(resources, problem.groups[g].demand);
    std::set<ResourceId> servers;
    for (const auto& [d, share] : shares) {
      if (!std::binary_search(s.shared.begin(), s.shared.end(), d)) {
        return fmt::format("group {}: a left-out share for {}, which it does not demand", g,
                           d < resources.size() ? resources[d].name : std::to_string(d));
      }
      if (share > static_cast<std::uint64_t>(largest_price))
        return fmt::format("group {}: a left-out share above 2^40", g);
      for (ResourceId server : resources.servers_of(d)) servers.insert(server);
    }
    for (ResourceId server : servers) {
      const Resource& r = resources[server];
      if (r.exclusive || r.kind == Kind::mechanics) continue;
      WidePrice sum = 0;
      for (const auto& [d, share] : shares) sum += resources.serves(server, d) ? static_cast<WidePrice>(share) : 0;
      auto it = evidence.prices.find(server);
      const WidePrice price = it == evidence.prices.end() ? 0 : static_cast<WidePrice>(it->second);
      if (sum > price)
        return fmt::format("group {}: the left-out shares of what {} serves exceed its price", g, r.name);
    }
  }
  return "";
}

// Why the covers left out cannot matter. Give every resource t a price 0 <= y_t <= its weight. As for the
// price bound (covering_price_bound.cpp), every complete assignment, over any minimal covers, has
//   measure * price_scale >= sum over agents of price(its cover) - sum_t y_t * (B's instances + extra).
// Let f_g be a floor under the price of every minimal cover of group g (cover_price_floor: what its
// exclusive units cost plus the walk's bound at its root, which counts for every cover) and F the right
// side with every agent of every group at its floor. An assignment that puts an agent of g on a cover C
// has measure * price_scale >= F - f_g + price(C), so if price(C) >= (threshold - 1) * price_scale - F +
// f_g + 1 its measure (a whole number) reaches the threshold. The covers below that price must be listed;
// then a tree over the listed covers bounds every assignment. The walk finds every minimal cover below it.
LeftOut covers_left_out(const ResourceTable& resources, const CoveringProblem& problem, const Measure& measure,
                        std::uint64_t threshold, const LeftOutEvidence& evidence, std::size_t cap) {
  LeftOut out;
  if (threshold == 0) return out;
  const CoverPrices& prices = evidence.prices;
  const ResourceCounts none;
  auto shares_of = [&](std::size_t g) -> const ResourceCounts& {
    return g < evidence.shares.size() ? evidence.shares[g] : none;
  };
  WidePrice total = 0;
  for (const auto& [id, y] : prices) {
    WidePrice free = 0;
    for (int pool : {on_body, off_board}) {
      auto it = problem.available[pool].find(id);
      if (it != problem.available[pool].end()) free += it->second;
    }
    auto e = measure.extra.find(id);
    if (e != measure.extra.end()) free += e->second;
    total -= static_cast<WidePrice>(y) * free;
  }
  std::vector<WidePrice> floor(problem.groups.size(), 0);
  for (std::size_t g = 0; g < problem.groups.size(); ++g) {
    const DemandGroup& group = problem.groups[g];
    if (group.covers.empty()) {
      out.capped = true;  // no assignment over the list at all: nothing for a tree to bound
      return out;
    }
    floor[g] = cover_price_floor(resources, group.demand, prices, shares_of(g));
    if (floor[g] == no_limit) return out;  // no cover at all: no assignment to bound
    total += floor[g] * static_cast<WidePrice>(group.count);
  }
  for (std::size_t g = 0; g < problem.groups.size(); ++g) {
    const DemandGroup& group = problem.groups[g];
    if (group.all_listed) continue;
    const WidePrice below = static_cast<WidePrice>(threshold - 1) * price_scale - total + floor[g] + 1;
    if (below <= floor[g]) continue;  // no cover is that cheap
    const CoverList found = minimal_covers_below(resources, group.demand, prices, below, cap, shares_of(g));
    if (found.capped) out.capped = true;
    for (const Cover& c : found.covers) {
      if (!std::binary_search(group.covers.begin(), group.covers.end(), c)) out.missing.emplace_back(g, c);
    }
    if (out.capped) return out;
  }
  return out;
}

bool is_minimal_cover(const ResourceTable& resources, const Cover& cover, const Demand& demand) {
  const Split s = split(resources, demand);
  std::vector<ResourceId> servers;
  for (const auto& [id, n] : cover) {
    if (id >= resources.size()) return false;
    if (resources[id].exclusive) {
      auto it = s.exclusive_part.find(id);
      if (it == s.exclusive_part.end() || it->second != n) return false;
    } else {
      if (n != 1 || resources[id].kind == Kind::mechanics) return false;
      servers.push_back(id);
    }
  }
  for (const auto& [id, n] : s.exclusive_part) {
    if (cover.count(id) == 0) return false;
  }
  // Every shared demand served, and every server the only one of some demand.
  std::vector<std::size_t> alone(servers.size(), 0);
  for (ResourceId d : s.shared) {
    std::size_t serving = 0, which = 0;
    for (std::size_t i = 0; i < servers.size(); ++i) {
      if (resources.serves(servers[i], d)) ++serving, which = i;
    }
    if (serving == 0) return false;
    if (serving == 1) ++alone[which];
  }
  return std::all_of(alone.begin(), alone.end(), [](std::size_t n) { return n > 0; });
}

}  // namespace iinv::calc
