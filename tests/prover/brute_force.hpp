#pragma once
/// A second method for covering problems: every agent (not group) tries every cover, and usage is
/// counted directly against B's pools. Shared by the prover tests, the property tests and bench/core.
#include <cstdint>
#include <functional>
#include <limits>
#include <set>
#include <vector>

#include "calculus/covering.hpp"

namespace iinv::testing {

/// The least-cost additions found by trying every cover for every agent.
struct BruteResult {
  std::uint64_t least_cost = std::numeric_limits<std::uint64_t>::max();
  std::set<calc::ResourceCounts> least_additions;  // minimal under inclusion
  std::uint64_t assignments_tried = 0;
};

/// Instances B lacks when agent i takes choice[i] (agents listed group by group), mechanics dropped.
inline calc::ResourceCounts brute_additions(const calc::ResourceTable& resources, const calc::CoveringProblem& p,
                                            const std::vector<std::size_t>& agent_group,
                                            const std::vector<std::size_t>& choice) {
  std::array<calc::ResourceCounts, 2> used;
  for (std::size_t i = 0; i < choice.size(); ++i) {
    const calc::DemandGroup& g = p.groups[agent_group[i]];
    for (const auto& [id, n] : g.covers[choice[i]]) used[g.pool][id] += n;
  }
  calc::ResourceCounts out;
  for (int pool : {0, 1}) {
    for (const auto& [id, n] : used[pool]) {
      if (resources[id].kind == calc::Kind::mechanics) continue;
      auto it = p.available[pool].find(id);
      const std::uint64_t have = it == p.available[pool].end() ? 0 : it->second;
      if (n > have) out[id] += n - have;
    }
  }
  return out;
}

inline bool contains(const calc::ResourceCounts& big, const calc::ResourceCounts& small) {
  for (const auto& [id, n] : small) {
    auto it = big.find(id);
    if (it == big.end() || it->second < n) return false;
  }
  return true;
}

/// Tries every agent on every cover (prod |covers|^count choices); only for small instances. With
/// `skip_symmetric`, identical agents of one group take non-decreasing cover indices: the same multisets,
/// far fewer tries (the tests use it; the benchmark's baseline does not).
inline BruteResult brute_least(const calc::ResourceTable& resources, const calc::CoveringProblem& p,
                               bool skip_symmetric = true) {
  std::vector<std::size_t> agent_group;
  for (std::size_t g = 0; g < p.groups.size(); ++g) agent_group.insert(agent_group.end(), p.groups[g].count, g);
  BruteResult out;
  std::set<calc::ResourceCounts> at_least;
  std::vector<std::size_t> choice(agent_group.size(), 0);
  std::function<void(std::size_t)> go = [&](std::size_t i) {
    if (i == choice.size()) {
      ++out.assignments_tried;
      const calc::ResourceCounts add = brute_additions(resources, p, agent_group, choice);
      const std::uint64_t cost = calc::total_cost(resources, add);
      if (cost < out.least_cost) {
        out.least_cost = cost;
        at_least.clear();
      }
      if (cost == out.least_cost) at_least.insert(add);
      return;
    }
    // Identical agents of one group take non-decreasing cover indices: the same multisets, far fewer tries.
    const bool same_group_as_previous = skip_symmetric && i > 0 && agent_group[i] == agent_group[i - 1];
    const std::size_t first = same_group_as_previous ? choice[i - 1] : 0;
    for (std::size_t c = first; c < p.groups[agent_group[i]].covers.size(); ++c) {
      choice[i] = c;
      go(i + 1);
    }
  };
  go(0);
  if (p.groups.empty()) out.least_cost = 0, at_least.insert({});
  for (const calc::ResourceCounts& a : at_least) {
    bool minimal = true;
    for (const calc::ResourceCounts& b : at_least) {
      if (a != b && contains(a, b)) minimal = false;
    }
    if (minimal) out.least_additions.insert(a);
  }
  return out;
}

/// Calls `f` with every complete assignment (counts per group and cover) of a problem.
inline void for_each_assignment(const calc::CoveringProblem& p, const std::function<void(const calc::Assignment&)>& f) {
  calc::Assignment x(p.groups.size());
  std::function<void(std::size_t, std::size_t, std::uint64_t)> go = [&](std::size_t g, std::size_t c,
                                                                        std::uint64_t left) {
    if (g == p.groups.size()) return f(x);
    const std::size_t n = p.groups[g].covers.size();
    if (c == 0) x[g].assign(n, 0);
    if (n == 0) return;  // a demand nothing covers: no assignment at all
    if (c + 1 == n) {
      x[g][c] = left;
      return go(g + 1, 0, g + 1 < p.groups.size() ? p.groups[g + 1].count : 0);
    }
    for (std::uint64_t v = 0; v <= left; ++v) {
      x[g][c] = v;
      go(g, c + 1, left - v);
    }
  };
  go(0, 0, p.groups.empty() ? 0 : p.groups[0].count);
}

}  // namespace iinv::testing
