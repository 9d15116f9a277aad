#include "calculus/covering.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>

namespace iinv::calc {

CoveringProblem make_covering_problem(const ResourceTable& resources, const SkillTable& skills, const Protocol& a,
                                      const Signature& b, std::size_t cover_cap, CoverMemo* memo) {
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
      CoverList list = minimal_covers_of(resources, d, cover_cap, memo);
      p.covers_capped = p.covers_capped || list.capped;
      g.all_listed = !list.capped;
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
      CoverList list = minimal_covers_of(resources, g.demand, cover_cap, memo);
      p.covers_capped = p.covers_capped || list.capped;
      g.all_listed = !list.capped;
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
      if (x[g][c] == 0) continue;  // most covers of a large class take no agent: no entry for them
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
  // A slot per resource id rather than a map: on a large problem the covers hold 10^5 entries, and the
  // map's look-ups were most of the time spent building this view (which each search does once).
  constexpr std::size_t unused = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> index;
  for (const DemandGroup& g : problem.groups) {
    for (const Cover& c : g.covers) {
      for (const auto& [id, n] : c) {
        if (id >= index.size()) index.resize(id + 1, unused);
        index[id] = 0;
      }
    }
  }
  for (ResourceId id = 0; id < index.size(); ++id) {
    if (index[id] == unused) continue;
    index[id] = types_.size();
    types_.push_back(id);  // in increasing id order, so type_of can search it
  }
  const std::size_t next = types_.size();
  unit_weights_ = measure.unit_weights;
  available_.assign(next, {0, 0});
  weight_.assign(next, 0);
  extra_.assign(next, 0);
  for (std::size_t slot = 0; slot < next; ++slot) {
    const ResourceId id = types_[slot];
    for (int pool : {on_body, off_board}) {
      auto it = problem.available[pool].find(id);
      if (it != problem.available[pool].end()) available_[slot][pool] = static_cast<std::int64_t>(it->second);
    }
    weight_[slot] = measure.unit_weights ? 1 : static_cast<std::int64_t>(resources[id].cost);
    auto e = measure.extra.find(id);
    if (e != measure.extra.end()) extra_[slot] = static_cast<std::int64_t>(e->second);
  }
  covers_.reserve(problem.groups.size());
  for (const DemandGroup& g : problem.groups) {
    std::vector<std::vector<Entry>> group_covers;
    group_covers.reserve(g.covers.size());
    for (const Cover& c : g.covers) {
      std::vector<Entry> entries;
      entries.reserve(c.size());
      for (const auto& [id, n] : c) entries.push_back({index[id], static_cast<std::int64_t>(n)});
      group_covers.push_back(std::move(entries));
    }
    covers_.push_back(std::move(group_covers));
  }
}

std::optional<std::size_t> DenseCovering::type_of(ResourceId id) const {
  auto it = std::lower_bound(types_.begin(), types_.end(), id);
  if (it == types_.end() || *it != id) return std::nullopt;
  return static_cast<std::size_t>(it - types_.begin());
}

std::int64_t DenseCovering::price_limit(std::size_t type) const {
  return weight_[type] >= largest_price / price_scale ? largest_price : weight_[type] * price_scale;
}

std::int64_t DenseCovering::free_supply(std::size_t type) const {
  return available_[type][0] + available_[type][1] + extra_[type];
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
      if (x[g][c] == 0) continue;
      for (const Entry& e : covers_[g][c]) used[e.type][pool] += e.count * static_cast<std::int64_t>(x[g][c]);
    }
  }
  return static_cast<std::uint64_t>(measure_of(used));
}

std::vector<std::uint64_t> DenseCovering::breakpoints(const PartialAssignment& partial, std::size_t group,
                                                      std::size_t cover, CountInterval range) const {
  std::vector<std::array<std::int64_t, 2>> used(available_.size(), {0, 0});
  for (std::size_t g = 0; g < covers_.size() && g < partial.size(); ++g) {
    for (std::size_t c = 0; c < partial[g].size() && c < covers_[g].size(); ++c) {
      if (g == group && c == cover) continue;
      for (const Entry& e : covers_[g][c]) {
        used[e.type][problem_.groups[g].pool] += e.count * static_cast<std::int64_t>(partial[g][c].lo);
      }
    }
  }
  const int pool = problem_.groups[group].pool;
  std::vector<std::uint64_t> out;
  for (const Entry& e : covers_[group][cover]) {
    for (std::int64_t room : {available_[e.type][pool] - used[e.type][pool],
                              available_[e.type][pool] - used[e.type][pool] + extra_[e.type]}) {
      if (room < 0) continue;
      const auto at = static_cast<std::uint64_t>(room / e.count);
      if (at >= range.lo && at <= range.hi) out.push_back(at);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The least the `agents` agents of one class add to measure(used), each taking one of `class_covers`
// beyond `common`. For a type with free room F at `used` (B's spare instances in this pool plus unspent
// extra), m agents of one cover that need u units each cost at least w * max(0, m * u - F); with F = 0 this
// is w * m * u. Each cover's cost is so a convex piecewise-linear function of its m, and the least sum
// with the m adding up to `agents` takes the cheapest slopes first. Giving every cover (and every class)
// the whole room F only lowers the result, since w * max(0, x + y - F) >= w * max(0, x - F) + w * max(0, y - F).
// The room is rounded up to whole agents (ceil(F / u)), which again only lowers it.
std::int64_t DenseCovering::class_increment(const std::vector<std::array<std::int64_t, 2>>& used, int pool,
                                            const std::vector<std::vector<Entry>>& group_covers,
                                            const std::vector<std::size_t>& class_covers,
                                            const std::vector<std::int64_t>& common, std::int64_t agents) const {
  struct Segment {
    std::int64_t slope;
    std::int64_t length;  // agents; -1 for no limit
  };
  std::vector<Segment> segments;
  std::vector<std::pair<std::int64_t, std::int64_t>> breaks;  // (agents at which room runs out, added slope)
  for (std::size_t c : class_covers) {
    std::int64_t slope = 0;
    breaks.clear();
    for (const Entry& e : group_covers[c]) {
      const std::int64_t units = e.count - common[e.type];
      if (units <= 0) continue;
      const std::size_t t = e.type;
      const std::int64_t missing = std::max<std::int64_t>(0, used[t][0] - available_[t][0]) +
                                   std::max<std::int64_t>(0, used[t][1] - available_[t][1]);
      const std::int64_t room = std::max<std::int64_t>(0, available_[t][pool] - used[t][pool]) +
                                std::max<std::int64_t>(0, extra_[t] - missing);
      if (room == 0) slope += weight_[t] * units;
      else breaks.emplace_back((room + units - 1) / units, weight_[t] * units);
    }
    std::sort(breaks.begin(), breaks.end());
    std::int64_t at = 0;
    for (const auto& [agents_at, added] : breaks) {
      if (agents_at > at) segments.push_back({slope, agents_at - at});
      at = std::max(at, agents_at);
      slope += added;
    }
    segments.push_back({slope, -1});
  }
  std::sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) { return a.slope < b.slope; });
  std::int64_t left = agents, total = 0;
  for (const Segment& s : segments) {
    if (left == 0) break;
    const std::int64_t take = s.length < 0 ? left : std::min(left, s.length);
    total += s.slope * take;
    left -= take;
  }
  return total;
}

// The bound. Let U be the usage of the decided counts at their low ends, plus what the agents not yet
// placed must use at the least. Of a group's agents beyond the low ends, at least (count minus the
// decided highs) take an undecided cover, and the rest take an open decided cover or an undecided one; so
// every completion has at least that many agents in each of these two classes, and each agent of a class
// uses at least what all the class's covers have in common. The measure is nondecreasing in usage and its
// one-unit increments only grow as usage grows (each type's term is a convex nondecreasing function of its
// two pool usages), so every complete assignment costs at least measure(U) plus, for every such agent, the
// cheapest increment at U of the rest of some cover of its class. When every count is fixed the bound is
// the exact measure.
std::int64_t DenseCovering::counting_bound(const PartialAssignment& partial) const {
  std::vector<std::array<std::int64_t, 2>> used(available_.size(), {0, 0});
  struct Pending {
    std::size_t group;
    std::int64_t agents;
    std::vector<std::size_t> class_covers;
    std::vector<std::int64_t> common;
  };
  std::vector<Pending> pending;
  std::vector<std::int64_t> count_in(available_.size(), 0);
  // Adds `agents` agents that each take one of `class_covers`: their common part now, the rest as pending.
  auto add_class = [&](std::size_t g, int pool, std::int64_t agents, std::vector<std::size_t> class_covers) {
    if (agents <= 0 || class_covers.empty()) return;
    std::vector<std::int64_t> common(available_.size(), std::numeric_limits<std::int64_t>::max());
    for (std::size_t c : class_covers) {
      std::fill(count_in.begin(), count_in.end(), 0);
      for (const Entry& e : covers_[g][c]) count_in[e.type] = e.count;
      for (std::size_t t = 0; t < common.size(); ++t) common[t] = std::min(common[t], count_in[t]);
    }
    for (std::size_t t = 0; t < common.size(); ++t) used[t][pool] += common[t] * agents;
    pending.push_back({g, agents, std::move(class_covers), std::move(common)});
  };
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    const auto& decided = g < partial.size() ? partial[g] : std::vector<CountInterval>{};
    const auto& group_covers = covers_[g];
    const int pool = problem_.groups[g].pool;
    const auto n = static_cast<std::int64_t>(problem_.groups[g].count);
    std::int64_t sum_lo = 0, sum_hi = 0;
    bool all_exact = true;
    std::vector<std::size_t> open_covers;
    for (std::size_t c = 0; c < decided.size() && c < group_covers.size(); ++c) {
      sum_lo += static_cast<std::int64_t>(decided[c].lo);
      sum_hi += static_cast<std::int64_t>(decided[c].hi);
      if (decided[c].lo != decided[c].hi) {
        all_exact = false;
        open_covers.push_back(c);
      }
      for (const Entry& e : group_covers[c]) used[e.type][pool] += e.count * static_cast<std::int64_t>(decided[c].lo);
    }
    const std::size_t first_undecided = decided.size();
    if (all_exact && first_undecided + 1 == group_covers.size()) {
      // The last cover takes exactly what is left.
      for (const Entry& e : group_covers.back()) used[e.type][pool] += e.count * std::max<std::int64_t>(0, n - sum_lo);
      continue;
    }
    std::vector<std::size_t> undecided;
    for (std::size_t c = first_undecided; c < group_covers.size(); ++c) undecided.push_back(c);
    const std::int64_t must_take_undecided = undecided.empty() ? 0 : std::max<std::int64_t>(0, n - sum_hi);
    std::vector<std::size_t> open_or_undecided = open_covers;
    open_or_undecided.insert(open_or_undecided.end(), undecided.begin(), undecided.end());
    const std::int64_t others = std::max<std::int64_t>(0, n - sum_lo) - must_take_undecided;
    add_class(g, pool, must_take_undecided, std::move(undecided));
    add_class(g, pool, others, std::move(open_or_undecided));
  }
  std::int64_t bound = measure_of(used);
  for (const Pending& p : pending)
    bound += class_increment(used, problem_.groups[p.group].pool, covers_[p.group], p.class_covers, p.common, p.agents);
  return bound;
}

}  // namespace iinv::calc
