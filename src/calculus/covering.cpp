#include "calculus/covering.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace iinv::calc {

CoveringProblem make_covering_problem(const ResourceTable& resources, const SkillTable& skills, const Protocol& a,
                                      const Signature& b) {
  CoveringProblem p;
  p.available[on_body] = b.pool();
  p.available[off_board] = b.protocol->offboard;
  // Group A's agents by demand: identical agents and array elements are one group with a count.
  std::map<ResourceCounts, std::size_t> group_of;
  for (const Agent& agent : a.agents) {
    Demand d = peak_demand(resources, skills, agent.program, agent.inventory);
    if (d.units.empty()) continue;
    auto [it, inserted] = group_of.emplace(d.units, p.groups.size());
    if (inserted) {
      DemandGroup g;
      g.demand = d;
      CoverList list = minimal_covers(resources, d, {});
      p.covers_capped = p.covers_capped || list.capped;
      g.covers = std::move(list.covers);
      p.groups.push_back(std::move(g));
    }
    DemandGroup& g = p.groups[it->second];
    g.agents.push_back(agent.is_array ? agent.name + "[" + std::to_string(agent.count) + "]" : agent.name);
    g.count += agent.count;
    g.demand.mechanics.insert(d.mechanics.begin(), d.mechanics.end());
  }
  if (!a.offboard.empty()) {
    DemandGroup g;
    g.agents.push_back("(off-board)");
    g.count = 1;
    g.pool = off_board;
    for (const auto& [id, n] : a.offboard) {
      if (resources[id].kind == Kind::mechanics) g.demand.mechanics.insert(id);
      else g.demand.units[id] = n;
    }
    if (!g.demand.units.empty()) {
      CoverList list = minimal_covers(resources, g.demand, {});
      p.covers_capped = p.covers_capped || list.capped;
      g.covers = std::move(list.covers);
      p.groups.push_back(std::move(g));
    }
  }
  return p;
}

std::array<ResourceCounts, 2> usage(const CoveringProblem& p, const Assignment& x) {
  std::array<ResourceCounts, 2> used;
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    for (std::size_t c = 0; c < p.groups[g].covers.size(); ++c) {
      for (const auto& [id, n] : p.groups[g].covers[c]) used[p.groups[g].pool][id] += n * x[g][c];
    }
  }
  return used;
}

ResourceCounts additions_needed(const CoveringProblem& p, const Assignment& x) {
  const auto used = usage(p, x);
  ResourceCounts out;
  for (int pool : {on_body, off_board}) {
    for (const auto& [id, n] : used[pool]) {
      auto it = p.available[pool].find(id);
      const std::uint64_t have = it == p.available[pool].end() ? 0 : it->second;
      if (n > have) out[id] += n - have;
    }
  }
  return out;
}

std::uint64_t measure_value(const ResourceTable& resources, const Measure& m, const ResourceCounts& additions) {
  std::uint64_t sum = 0;
  for (const auto& [id, n] : additions) {
    if (resources[id].kind == Kind::mechanics) continue;
    auto it = m.extra.find(id);
    const std::uint64_t extra = it == m.extra.end() ? 0 : it->second;
    if (n > extra) sum += (n - extra) * (m.unit_weights ? 1 : resources[id].cost);
  }
  return sum;
}

bool assignment_shape_ok(const CoveringProblem& p, const Assignment& x) {
  if (x.size() != p.groups.size()) return false;
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    if (x[g].size() != p.groups[g].covers.size()) return false;
    std::uint64_t sum = 0;
    for (std::uint64_t v : x[g]) {
      if (v > p.groups[g].count) return false;
      sum += v;
    }
    if (sum != p.groups[g].count) return false;
  }
  return true;
}

DenseCovering::DenseCovering(const ResourceTable& resources, const CoveringProblem& problem, const Measure& measure)
    : problem_(problem) {
  std::map<ResourceId, std::size_t> index;
  for (const DemandGroup& g : problem.groups) {
    for (const Cover& c : g.covers) {
      for (const auto& [id, n] : c) index.emplace(id, 0);
    }
  }
  std::size_t next = 0;
  for (auto& [id, slot] : index) slot = next++;
  available_.assign(next, {0, 0});
  weight_.assign(next, 0);
  extra_.assign(next, 0);
  for (const auto& [id, slot] : index) {
    for (int pool : {on_body, off_board}) {
      auto it = problem.available[pool].find(id);
      if (it != problem.available[pool].end()) available_[slot][pool] = static_cast<std::int64_t>(it->second);
    }
    weight_[slot] = measure.unit_weights ? 1 : static_cast<std::int64_t>(resources[id].cost);
    auto e = measure.extra.find(id);
    if (e != measure.extra.end()) extra_[slot] = static_cast<std::int64_t>(e->second);
  }
  for (const DemandGroup& g : problem.groups) {
    std::vector<std::vector<Entry>> group_covers;
    for (const Cover& c : g.covers) {
      std::vector<Entry> entries;
      for (const auto& [id, n] : c) entries.push_back({index.at(id), static_cast<std::int64_t>(n)});
      group_covers.push_back(std::move(entries));
    }
    covers_.push_back(std::move(group_covers));
  }
}

std::int64_t DenseCovering::measure_of(const std::vector<std::array<std::int64_t, 2>>& used) const {
  std::int64_t sum = 0;
  for (std::size_t t = 0; t < used.size(); ++t) {
    const std::int64_t missing = std::max<std::int64_t>(0, used[t][0] - available_[t][0]) +
                                 std::max<std::int64_t>(0, used[t][1] - available_[t][1]);
    sum += weight_[t] * std::max<std::int64_t>(0, missing - extra_[t]);
  }
  return sum;
}

std::uint64_t DenseCovering::value(const Assignment& x) const {
  std::vector<std::array<std::int64_t, 2>> used(available_.size(), {0, 0});
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    const int pool = problem_.groups[g].pool;
    for (std::size_t c = 0; c < covers_[g].size(); ++c) {
      for (const Entry& e : covers_[g][c]) used[e.type][pool] += e.count * static_cast<std::int64_t>(x[g][c]);
    }
  }
  return static_cast<std::uint64_t>(measure_of(used));
}

// The bound. Let U be the usage of the decided counts at their low ends, plus, for each group, its
// fewest possible undecided agents (count minus the decided highs) times what all its undecided covers
// have in common. The measure is nondecreasing in usage and its one-unit increments only grow as usage
// grows (each type's term is a convex nondecreasing function of its two pool usages), so every complete
// assignment costs at least measure(U) plus, for every undecided agent, the cheapest increment at U of the
// rest of some undecided cover. When every count is fixed the bound is the exact measure.
std::uint64_t DenseCovering::lower_bound(const PartialAssignment& partial) const {
  std::vector<std::array<std::int64_t, 2>> used(available_.size(), {0, 0});
  struct Pending {
    std::size_t group;
    std::int64_t agents;
    std::size_t first_cover;
    std::vector<std::int64_t> common;
  };
  std::vector<Pending> pending;
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    const auto& decided = g < partial.size() ? partial[g] : std::vector<CountInterval>{};
    const auto& group_covers = covers_[g];
    const int pool = problem_.groups[g].pool;
    const auto n = static_cast<std::int64_t>(problem_.groups[g].count);
    std::int64_t sum_lo = 0, sum_hi = 0;
    bool all_exact = true;
    for (std::size_t c = 0; c < decided.size(); ++c) {
      sum_lo += static_cast<std::int64_t>(decided[c].lo);
      sum_hi += static_cast<std::int64_t>(decided[c].hi);
      all_exact = all_exact && decided[c].lo == decided[c].hi;
      for (const Entry& e : group_covers[c]) used[e.type][pool] += e.count * static_cast<std::int64_t>(decided[c].lo);
    }
    std::size_t first_undecided = decided.size();
    std::int64_t rest = std::max<std::int64_t>(0, n - sum_hi);
    if (all_exact && first_undecided + 1 == group_covers.size()) {
      // The last cover takes exactly what is left.
      for (const Entry& e : group_covers.back()) used[e.type][pool] += e.count * std::max<std::int64_t>(0, n - sum_lo);
      continue;
    }
    if (first_undecided >= group_covers.size() || rest == 0) continue;
    std::vector<std::int64_t> common(available_.size(), std::numeric_limits<std::int64_t>::max());
    std::vector<std::int64_t> count_in(available_.size(), 0);
    for (std::size_t c = first_undecided; c < group_covers.size(); ++c) {
      std::fill(count_in.begin(), count_in.end(), 0);
      for (const Entry& e : group_covers[c]) count_in[e.type] = e.count;
      for (std::size_t t = 0; t < common.size(); ++t) common[t] = std::min(common[t], count_in[t]);
    }
    for (std::size_t t = 0; t < common.size(); ++t) used[t][pool] += common[t] * rest;
    pending.push_back({g, rest, first_undecided, std::move(common)});
  }
  std::int64_t bound = measure_of(used);
  for (const Pending& p : pending) {
    const int pool = problem_.groups[p.group].pool;
    std::int64_t cheapest = std::numeric_limits<std::int64_t>::max();
    for (std::size_t c = p.first_cover; c < covers_[p.group].size(); ++c) {
      std::int64_t increment = 0;
      for (const Entry& e : covers_[p.group][c]) {
        const std::int64_t units = e.count - p.common[e.type];
        if (units <= 0) continue;
        const std::size_t t = e.type;
        const std::int64_t missing = std::max<std::int64_t>(0, used[t][0] - available_[t][0]) +
                                     std::max<std::int64_t>(0, used[t][1] - available_[t][1]);
        if (used[t][pool] >= available_[t][pool] && missing >= extra_[t]) increment += weight_[t] * units;
      }
      cheapest = std::min(cheapest, increment);
    }
    bound += cheapest * p.agents;
  }
  return static_cast<std::uint64_t>(bound);
}

}  // namespace iinv::calc
