// Covers by price and the covers a tree may leave out (priced_covers.hpp), on a demand small enough to list
// by hand. Resources: a, b, c cost 3 each; p provides a and b, q provides b and c, both cost 4. The minimal
// covers of {a, b, c} are {a, b, c} (9), {c, p} (7), {a, q} (7) and {p, q} (8): each of their servers is
// the only one of some demand, and every other hitting set holds one of these.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "calculus/priced_covers.hpp"

namespace iinv::calc {
namespace {

struct Example {
  ResourceTable resources;
  ResourceId a{}, b{}, c{}, p{}, q{};
  Demand demand;
  CoverPrices cost;  // every resource at its cost

  Example() {
    auto add = [&](std::string name, std::uint64_t price, std::vector<ResourceId> provides) {
      Resource r;
      r.name = std::move(name);
      r.kind = Kind::sensor;
      r.cost = price;
      r.provides = std::move(provides);
      return resources.add(std::move(r));
    };
    a = add("a", 3, {});
    b = add("b", 3, {});
    c = add("c", 3, {});
    p = add("p", 4, {a, b});
    q = add("q", 4, {b, c});
    resources.close();
    demand.units = {{a, 1}, {b, 1}, {c, 1}};
    for (ResourceId r : {a, b, c, p, q}) cost[r] = resources[r].cost * price_scale;
  }

  Cover cover(std::vector<ResourceId> ids) const {
    Cover out;
    for (ResourceId id : ids) out[id] = 1;
    return out;
  }

  CoveringProblem one_agent(std::vector<Cover> listed) const {
    CoveringProblem problem;
    DemandGroup g;
    g.count = 1;
    g.demand = demand;
    g.covers = std::move(listed);
    std::sort(g.covers.begin(), g.covers.end());
    g.all_listed = false;
    problem.groups.push_back(std::move(g));
    problem.covers_capped = true;
    return problem;
  }
};

TEST(PricedCovers, ListsTheCoversBelowAPrice) {
  Example e;
  // Below 8: the two of price 7; below 8 and a bit: {p, q} too; below 100: all four.
  EXPECT_EQ(minimal_covers_below(e.resources, e.demand, e.cost, 8 * price_scale, 100).covers,
            (std::vector<Cover>{e.cover({e.a, e.q}), e.cover({e.c, e.p})}));  // sorted by id
  EXPECT_EQ(minimal_covers_below(e.resources, e.demand, e.cost, 8 * price_scale + 1, 100).covers.size(), 3u);
  EXPECT_EQ(minimal_covers_below(e.resources, e.demand, e.cost, 100 * price_scale, 100).covers.size(), 4u);
  const std::optional<Cover> least = least_priced_cover(e.resources, e.demand, e.cost);
  ASSERT_TRUE(least.has_value());
  EXPECT_EQ(cover_price(*least, e.cost), 7 * price_scale);
  EXPECT_TRUE(is_minimal_cover(e.resources, e.cover({e.p, e.q}), e.demand));
  EXPECT_FALSE(is_minimal_cover(e.resources, e.cover({e.a, e.p, e.q}), e.demand));  // a serves nothing alone
}

// One agent, nothing free, prices at cost: the floor f of every cover is the ratio bound, 4/2 = 2 per
// demand through p or q, 6 in all; with one agent F = f, so a tree for measure >= t must list every cover
// priced below (t - 1) * 2^20 - F + f + 1 = (t - 1) * 2^20 + 1, i.e. at most t - 1.
TEST(PricedCovers, ATreeLeavesOutOnlyCoversTooDearToMatter) {
  Example e;
  const Measure by_cost{{}, false};
  const LeftOutEvidence prices{e.cost, {}};
  // Threshold 7 (nothing costs less than 7): nothing needs listing beyond {a, q}.
  EXPECT_TRUE(covers_left_out(e.resources, e.one_agent({e.cover({e.a, e.q})}), by_cost, 7, prices).missing.empty());
  // Threshold 8 (the least is 7, so this is false): {c, p} at 7 is missing, and must be.
  const LeftOut left = covers_left_out(e.resources, e.one_agent({e.cover({e.a, e.q})}), by_cost, 8, prices);
  ASSERT_EQ(left.missing.size(), 1u);
  EXPECT_EQ(left.missing.front().second, e.cover({e.c, e.p}));
  // Prices at zero prove nothing: every cover would have to be listed.
  EXPECT_EQ(covers_left_out(e.resources, e.one_agent({e.cover({e.a, e.q})}), by_cost, 7, {}).missing.size(), 3u);
  // Shares above a server's price are refused: a and p's shares for a and b add up to 5 > 4 for p.
  LeftOutEvidence greedy = prices;
  greedy.shares = {ResourceCounts{{e.a, 3 * price_scale}, {e.b, 2 * price_scale}}};
  EXPECT_NE(left_out_error(e.resources, e.one_agent({e.cover({e.a, e.q})}), by_cost, greedy), "");
  // Feasible shares (2 each: p's and q's add up to 4, a's, b's, c's to 2) pass.
  greedy.shares = {ResourceCounts{{e.a, 2 * price_scale}, {e.b, 2 * price_scale}, {e.c, 2 * price_scale}}};
  EXPECT_EQ(left_out_error(e.resources, e.one_agent({e.cover({e.a, e.q})}), by_cost, greedy), "");
  // A price above a resource's cost is refused.
  LeftOutEvidence dear{{{e.p, 5 * price_scale}}, {}};
  EXPECT_NE(left_out_error(e.resources, e.one_agent({e.cover({e.a, e.q})}), by_cost, dear), "");
}

// The priced walk against brute force on random small demands: every subset of the servers is tried, the
// minimal covers kept (each demand served, each server the only one of some demand) and priced. Prices
// sit anywhere in [0, cost], many at 0 (B's free instances: the degenerate prices under which the walk's
// bound, dual ascent from the shares, has to cut), with the ratio dual as shares, shares of 0, or none.
// Whatever the bound, the walk must find exactly the covers below each price and the least price.
TEST(PricedCovers, TheWalkFindsWhatBruteForceFinds) {
  std::mt19937_64 rng(20261225);
  auto pick = [&](std::uint64_t lo, std::uint64_t hi) {
    return std::uniform_int_distribution<std::uint64_t>(lo, hi)(rng);
  };
  for (int instance = 0; instance < 60; ++instance) {
    ResourceTable resources;
    const std::size_t kinds = pick(4, 7), providers = pick(3, 6);
    std::vector<ResourceId> all;
    for (std::size_t k = 0; k < kinds; ++k) {
      Resource r;
      r.name = "b" + std::to_string(k);
      r.kind = Kind::sensor;
      r.cost = pick(1, 9);
      all.push_back(resources.add(std::move(r)));
    }
    for (std::size_t p = 0; p < providers; ++p) {
      Resource r;
      r.name = "p" + std::to_string(p);
      r.kind = Kind::sensor;
      std::vector<ResourceId> some = all;
      std::shuffle(some.begin(), some.end(), rng);
      some.resize(pick(2, 3));
      std::sort(some.begin(), some.end());
      r.provides = some;
      r.cost = pick(2, 12);
      all.push_back(resources.add(std::move(r)));
    }
    resources.close();
    Demand demand;
    for (std::size_t k = 0; k < kinds; ++k)
      if (k < 3 || pick(0, 3) > 0) demand.units[all[k]] = 1;
    CoverPrices prices;
    for (ResourceId r : all) {
      const std::uint64_t y = pick(0, 2) == 0 ? 0 : pick(0, resources[r].cost * price_scale);
      if (y > 0) prices[r] = y;
    }
    auto price_of = [&](ResourceId r) -> WidePrice {
      auto it = prices.find(r);
      return it == prices.end() ? 0 : it->second;
    };
    // Brute force: every subset of the servers.
    std::vector<ResourceId> servers;
    for (const auto& [d, n] : demand.units)
      for (ResourceId s : resources.servers_of(d)) servers.push_back(s);
    std::sort(servers.begin(), servers.end());
    servers.erase(std::unique(servers.begin(), servers.end()), servers.end());
    std::vector<std::pair<WidePrice, Cover>> minimal;
    for (std::uint64_t mask = 1; mask < (std::uint64_t{1} << servers.size()); ++mask) {
      Cover c;
      WidePrice price = 0;
      for (std::size_t i = 0; i < servers.size(); ++i)
        if (mask >> i & 1) c[servers[i]] = 1, price += price_of(servers[i]);
      bool covers = true;
      std::map<ResourceId, std::size_t> alone;
      for (const auto& [d, n] : demand.units) {
        std::size_t serving = 0;
        ResourceId which = 0;
        for (const auto& [s, one] : c)
          if (resources.serves(s, d)) ++serving, which = s;
        covers = covers && serving > 0;
        if (serving == 1) ++alone[which];
      }
      if (covers && alone.size() == c.size()) minimal.emplace_back(price, c);
    }
    ASSERT_FALSE(minimal.empty());
    WidePrice least = minimal.front().first;
    for (const auto& [price, c] : minimal) least = std::min(least, price);
    // Shares: the ratio dual (each demand the least price per demand served over its servers, feasible
    // since a server's demands then share at most its price), none, or 0.
    ResourceCounts ratio;
    for (const auto& [d, n] : demand.units) {
      WidePrice share = price_of(resources.servers_of(d).front()) * 1000;
      for (ResourceId s : resources.servers_of(d)) {
        std::size_t served = 0;
        for (const auto& [d2, n2] : demand.units) served += resources.serves(s, d2) ? 1 : 0;
        share = std::min(share, price_of(s) / static_cast<WidePrice>(served));
      }
      if (share > 0) ratio[d] = static_cast<std::uint64_t>(share);
    }
    for (const ResourceCounts& shares : {ResourceCounts{}, ratio}) {
      EXPECT_LE(cover_price_floor(resources, demand, prices, shares), least) << instance;
      bool proved = false;
      const std::optional<Cover> found = least_priced_cover(resources, demand, prices, shares, cover_walk_cap, &proved);
      ASSERT_TRUE(found.has_value()) << instance;
      EXPECT_TRUE(proved);
      EXPECT_EQ(cover_price(*found, prices), least) << instance;
      for (WidePrice band :
           {WidePrice{1}, WidePrice{price_scale}, 3 * WidePrice{price_scale}, 20 * WidePrice{price_scale}}) {
        std::vector<Cover> expected;
        for (const auto& [price, c] : minimal)
          if (price < least + band) expected.push_back(c);
        std::sort(expected.begin(), expected.end());
        const CoverList listed = minimal_covers_below(resources, demand, prices, least + band, 100000, shares);
        EXPECT_FALSE(listed.capped);
        EXPECT_EQ(listed.covers, expected) << instance;
      }
    }
  }
}

}  // namespace
}  // namespace iinv::calc
