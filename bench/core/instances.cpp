#include "instances.hpp"

#include <algorithm>
#include <random>

#include <fmt/format.h>

namespace iinv::bench {

CoveringInstance covering_instance(std::uint64_t seed, const InstanceShape& shape) {
  std::mt19937_64 rng(seed);
  auto pick = [&](std::uint64_t lo, std::uint64_t hi) {
    return std::uniform_int_distribution<std::uint64_t>(lo, hi)(rng);
  };
  CoveringInstance in;
  in.agents = shape.agents;
  // Kinds by level, bottom first; a kind provides one or two kinds of the level below and costs a bit more
  // than the cheaper of them, so serving two demands with one provider may or may not pay.
  const std::size_t levels = std::max<std::size_t>(1, std::min(shape.levels, shape.kinds));
  std::vector<std::vector<calc::ResourceId>> level(levels);
  std::vector<calc::ResourceId> shared;
  std::vector<std::uint64_t> cost_of;
  for (std::size_t k = 0; k < shape.kinds; ++k) {
    const std::size_t l = k * levels / shape.kinds;
    calc::Resource r;
    r.name = fmt::format("k{}", k);
    r.kind = calc::Kind::sensor;
    r.cost = pick(1, 3);
    if (l > 0) {
      const auto& below = level[l - 1];
      const calc::ResourceId first = below[pick(0, below.size() - 1)];
      r.provides.push_back(first);
      std::uint64_t cheapest = cost_of[first];
      if (below.size() > 1 && pick(0, 1)) {
        calc::ResourceId second = below[pick(0, below.size() - 1)];
        if (second != first) {
          r.provides.push_back(second);
          cheapest = std::min(cheapest, cost_of[second]);
        }
      }
      r.cost = cheapest + pick(0, 2);
    }
    cost_of.push_back(r.cost);
    const calc::ResourceId id = in.resources.add(std::move(r));
    level[l].push_back(id);
    shared.push_back(id);
  }
  std::vector<calc::ResourceId> effectors;
  for (std::size_t e = 0; e < 3; ++e) {
    calc::Resource r;
    r.name = fmt::format("e{}", e);
    r.kind = calc::Kind::effector;
    r.exclusive = true;
    r.cost = pick(1, 4);
    effectors.push_back(in.resources.add(std::move(r)));
  }
  in.resources.close();
  // Demands are mostly for kinds low in the chains, which many kinds above can serve.
  const std::size_t low = std::max<std::size_t>(1, level[0].size() + (levels > 1 ? level[1].size() : 0));
  for (std::size_t placed = 0; placed < shape.agents;) {
    calc::DemandGroup g;
    const std::uint64_t size = shape.mixed_groups ? pick(1, shape.group_size) : shape.group_size;
    g.count = std::min<std::uint64_t>(size, shape.agents - placed);
    placed += g.count;
    for (int attempt = 0; attempt < 64; ++attempt) {
      g.demand.units.clear();
      const std::size_t demanded = pick(1, std::min(shape.demanded, shape.kinds));
      for (std::size_t i = 0; i < demanded; ++i) g.demand.units[shared[pick(0, std::min(low, shared.size()) - 1)]] = 1;
      if (pick(0, 1)) g.demand.units[effectors[pick(0, effectors.size() - 1)]] = pick(1, 2);
      g.covers = calc::minimal_covers(in.resources, g.demand, {}).covers;
      if (g.covers.size() >= shape.min_covers && g.covers.size() <= shape.max_covers) break;
    }
    g.agents.push_back(fmt::format("g{}", in.problem.groups.size()));
    in.problem.groups.push_back(std::move(g));
  }
  // B's instances, over every kind: which of them to use, and for whom, is the choice.
  for (std::size_t i = 0; i < shape.agents * shape.offered_per_agent; ++i) {
    const calc::ResourceId r =
        pick(0, 3) == 0 ? effectors[pick(0, effectors.size() - 1)] : shared[pick(0, shared.size() - 1)];
    in.problem.available[calc::on_body][r] += 1;
  }
  return in;
}

}  // namespace iinv::bench
