#include "instances.hpp"

#include <random>

#include <fmt/format.h>

namespace iinv::bench {

CoveringInstance covering_instance(std::uint64_t seed, std::size_t agents, std::size_t kinds, std::size_t group_size) {
  std::mt19937_64 rng(seed);
  auto pick = [&](std::uint64_t lo, std::uint64_t hi) { return std::uniform_int_distribution<std::uint64_t>(lo, hi)(rng); };
  CoveringInstance in;
  in.agents = agents;
  // Shared kinds k0..: each provides one or two earlier kinds now and then (chains and small trees);
  // providers cost more than what they provide, so the choice is not obvious.
  std::vector<calc::ResourceId> shared;
  for (std::size_t k = 0; k < kinds; ++k) {
    calc::Resource r;
    r.name = fmt::format("k{}", k);
    r.kind = calc::Kind::sensor;
    r.cost = pick(1, 3);
    if (k > 0 && pick(0, 9) < 6) {
      r.provides.push_back(shared[pick(0, k - 1)]);
      if (k > 1 && pick(0, 1)) r.provides.push_back(shared[pick(0, k - 1)]);
      r.cost += pick(0, 2);
    }
    shared.push_back(in.resources.add(std::move(r)));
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
  for (std::size_t placed = 0; placed < agents;) {
    calc::DemandGroup g;
    g.count = std::min<std::uint64_t>(group_size, agents - placed);
    placed += g.count;
    const std::size_t demanded = pick(1, std::min<std::size_t>(3, kinds));
    for (std::size_t i = 0; i < demanded; ++i) g.demand.units[shared[pick(0, kinds - 1)]] = 1;
    if (pick(0, 1)) g.demand.units[effectors[pick(0, effectors.size() - 1)]] = pick(1, 2);
    g.covers = calc::minimal_covers(in.resources, g.demand, {}).covers;
    g.agents.push_back(fmt::format("g{}", in.problem.groups.size()));
    in.problem.groups.push_back(std::move(g));
  }
  // B offers about half of what A's cheapest covers would use, spread over the kinds.
  for (std::size_t i = 0; i < agents; ++i) {
    const calc::ResourceId r = pick(0, 3) == 0 ? effectors[pick(0, effectors.size() - 1)] : shared[pick(0, kinds - 1)];
    in.problem.available[calc::on_body][r] += 1;
  }
  return in;
}

}  // namespace iinv::bench
