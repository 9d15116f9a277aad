#include "instances.hpp"

#include <random>

#include <fmt/format.h>

namespace iinv::bench {

std::string large_spec(std::size_t target_bytes) {
  std::string out;
  out.reserve(target_bytes + 4096);
  // A block of a few resources, robots, skills and two protocols with claims between them, repeated with
  // fresh names: each block is a small, realistic spec, and every claim is decided.
  for (std::size_t b = 0; out.size() < target_bytes; ++b) {
    out += fmt::format(
        "# block {0}: a pusher and a steerer against one robot doing both\n"
        "resource motor-{0} : effector cost 2;\n"
        "resource contact-{0} : sensor;\n"
        "resource orientation-{0} : sensor;\n"
        "resource bumper-{0} : sensor cost 2 provides contact-{0}, orientation-{0};\n"
        "resource map-{0} : state bits 64;\n"
        "robot Lily-{0} has 2 motor-{0}, bumper-{0}, map-{0};\n"
        "robot Tommy-{0} has motor-{0}, contact-{0};\n"
        "skill push-{0} uses motor-{0};\n"
        "skill align-{0} uses motor-{0}, orientation-{0};\n"
        "skill steer-{0} uses motor-{0}, map-{0};\n"
        "skill touch-{0}? uses contact-{0};\n"
        "skill pusher-{0} = (push-{0} | align-{0}) until not touch-{0}?;\n"
        "protocol alone-{0} {{ agent r : Lily-{0} runs repeat (push-{0} | (align-{0} ; steer-{0})); }}\n"
        "protocol team-{0} {{\n"
        "  agent p : Lily-{0} runs repeat pusher-{0};\n"
        "  agent s : Lily-{0} runs repeat steer-{0};\n"
        "  link p -> s : heading bits 8;\n"
        "}}\n"
        "protocol crowd-{0} {{ agent cell[100] : Tommy-{0} runs push-{0} | touch-{0}?; }}\n"
        "claim team-{0} <=8 alone-{0} + motor-{0}, map-{0} minimal;\n"
        "claim not team-{0} <=0 alone-{0};\n"
        "claim alone-{0} <=0 team-{0};\n"
        "claim not crowd-{0} <= alone-{0};\n\n",
        b);
  }
  return out;
}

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
