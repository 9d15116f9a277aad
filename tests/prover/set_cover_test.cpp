// The prover on set covers whose demand has too many minimal covers to list (its list grown by pricing,
// docs/calculus.md "Covers left out"), with a few of B's providers free: the degenerate prices under
// which the prover once listed thousands of covers and gave up. The least cost and every least R* come
// from an independent exact method here, a dynamic program over the subsets of the kinds (the least cost
// of covering each subset, the free providers' kinds covered from the start) and a walk over the servers
// cut by it, which lists every set of bought servers that covers at the least cost.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include <fmt/format.h>

#include "driver/check.hpp"
#include "prover/claims.hpp"

namespace iinv::prover {
namespace {

struct Instance {
  std::string text;
  std::vector<std::uint64_t> cost;  // per server: kinds 0..K-1, then providers
  std::vector<std::uint32_t> mask;  // per server: the kinds it serves
  std::vector<std::string> name;
  std::uint32_t free_mask = 0;  // what B's providers serve
  std::set<std::size_t> free;   // B's providers, as servers
};

// As bench/core/set_cover_spec.cpp builds them, smaller: one agent needs every kind.
Instance make(std::uint64_t seed, std::size_t kinds, std::size_t providers, std::size_t supplied) {
  std::mt19937_64 rng(seed);
  auto pick = [&](std::uint64_t lo, std::uint64_t hi) {
    return std::uniform_int_distribution<std::uint64_t>(lo, hi)(rng);
  };
  Instance in;
  for (std::size_t k = 0; k < kinds; ++k) {
    in.cost.push_back(pick(3, 9));
    in.mask.push_back(std::uint32_t{1} << k);
    in.name.push_back(fmt::format("b{}", k));
    in.text += fmt::format("resource b{} : sensor cost {};\n", k, in.cost.back());
  }
  std::vector<std::size_t> all(kinds);
  std::iota(all.begin(), all.end(), 0);
  for (std::size_t p = 0; p < providers; ++p) {
    std::shuffle(all.begin(), all.end(), rng);
    std::vector<std::size_t> some(all.begin(), all.begin() + 3);
    std::sort(some.begin(), some.end());
    std::uint32_t m = 0;
    std::string list;
    for (std::size_t k : some) m |= std::uint32_t{1} << k, list += fmt::format("{}b{}", list.empty() ? "" : ", ", k);
    in.cost.push_back(pick(5, 13));
    in.mask.push_back(m);
    in.name.push_back(fmt::format("p{}", p));
    in.text += fmt::format("resource p{} : sensor cost {} provides {};\n", p, in.cost.back(), list);
  }
  in.text += "resource motor : effector;\n";
  std::string every, looked, carried = "motor";
  for (std::size_t k = 0; k < kinds; ++k) every += fmt::format("{}b{}", k ? ", " : "", k);
  for (std::size_t p = 0; p < supplied; ++p) {
    const std::size_t server = kinds + p * 3;  // providers 0, 3, 6, ...
    in.free.insert(server);
    in.free_mask |= in.mask[server];
    carried += ", " + in.name[server];
  }
  for (std::size_t k = 0; k < kinds; ++k)
    if (in.free_mask >> k & 1) looked += fmt::format(", b{}", k);
  in.text += fmt::format("skill survey uses {};\nrobot kit has {};\n", every, every);
  in.text += fmt::format("skill look uses motor{};\nrobot spare has {};\n", looked, carried);
  in.text += "protocol need { agent a : kit runs survey; }\nprotocol base { agent z : spare runs look; }\n";
  return in;
}

// Every set of bought servers that covers every kind (with the free ones) at the least cost, by name.
std::set<std::set<std::string>> least_covers(const Instance& in, std::size_t kinds, std::uint64_t& least) {
  const std::uint32_t full = (std::uint32_t{1} << kinds) - 1;
  constexpr std::uint64_t none = ~std::uint64_t{0} >> 1;
  std::vector<std::uint64_t> best(std::size_t{1} << kinds, none);  // least cost covering the mask
  best[0] = 0;
  for (std::uint32_t m = 0; m <= full; ++m) {
    if (best[m] == none) continue;
    for (std::size_t s = 0; s < in.cost.size(); ++s) {
      if (in.free.count(s)) continue;
      const std::uint32_t to = m | in.mask[s];
      best[to] = std::min(best[to], best[m] + in.cost[s]);
    }
  }
  // best[] of a superset may be lower than of a subset (it was reached in fewer steps); the least cost of
  // covering at least m is the least over its supersets.
  for (std::size_t bit = 0; bit < kinds; ++bit)
    for (std::uint32_t m = full; m + 1 > 0; --m)
      if (!(m >> bit & 1)) best[m] = std::min(best[m], best[m | (std::uint32_t{1} << bit)]);
  least = best[full & ~in.free_mask];
  std::set<std::set<std::string>> out;
  std::vector<std::size_t> chosen;
  auto walk = [&](auto&& self, std::size_t s, std::uint32_t covered, std::uint64_t cost) -> void {
    if (cost + best[full & ~covered] > least) return;
    if (covered == full) {
      std::set<std::string> names;
      for (std::size_t c : chosen) names.insert(in.name[c]);
      out.insert(names);
      return;
    }
    if (s == in.cost.size()) return;
    if (!in.free.count(s)) {
      chosen.push_back(s);
      self(self, s + 1, covered | in.mask[s], cost + in.cost[s]);
      chosen.pop_back();
    }
    self(self, s + 1, covered, cost);
  };
  walk(walk, 0, in.free_mask, 0);
  return out;
}

TEST(SetCover, LeastCostAndEveryLeastAdditionWithFreeProviders) {
  constexpr std::size_t kinds = 18, providers = 27;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (std::size_t supplied : {1u, 2u}) {
      const Instance in = make(seed, kinds, providers, supplied);
      driver::CheckedProgram p = driver::load_text("set-cover.iinv", in.text);
      ASSERT_FALSE(p.input_errors());
      const calc::ResourceTable& r = p.model.resources;
      const calc::Protocol need = *p.model.side("need");
      const calc::Protocol base = *p.model.side("base");
      const DirectionResult d = least_reduction(r, p.model.skills, need, base, ProverOptions{});
      ASSERT_FALSE(d.unknown) << seed << " " << d.unknown_reason;
      ASSERT_TRUE(d.least.complete);
      EXPECT_TRUE(d.problem.covers_capped) << "the list is complete: this instance does not test pricing";
      std::uint64_t least = 0;
      const std::set<std::set<std::string>> expected = least_covers(in, kinds, least);
      EXPECT_EQ(d.least.value, least) << seed << " " << supplied;
      std::set<std::set<std::string>> found;
      for (const calc::ResourceCounts& a : d.least.least_additions) {
        std::set<std::string> names;
        for (const auto& [id, n] : a) names.insert(r[id].name);
        found.insert(names);
      }
      if (!d.least.alternatives_capped) {
        EXPECT_EQ(found, expected) << seed << " " << supplied;
      }
      // And `need <= base + R* minimal` for the first, kernel-checked.
      calc::ClaimStatement c;
      c.lhs = "need";
      c.rhs = "base";
      c.text = "need <= base + R";
      c.additions = d.least.least_additions.front();
      c.minimal = true;
      const ClaimResult proved = decide_claim(r, p.model.skills, c, need, base, ProverOptions{});
      EXPECT_EQ(proved.verdict, Verdict::holds);
      EXPECT_TRUE(proved.kernel.accepted());
    }
  }
}

}  // namespace
}  // namespace iinv::prover
