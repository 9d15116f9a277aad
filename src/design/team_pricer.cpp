#include "design/team_pricer.hpp"

#include <algorithm>
#include <map>

namespace iinv::design {

TeamPricer::TeamPricer(const TeamProblem& p) {
  std::map<calc::ResourceId, std::size_t> index;
  for (const calc::DemandGroup& g : p.base.groups) {
    std::vector<std::vector<Entry>> group;
    for (const calc::Cover& c : g.covers) {
      std::vector<Entry> entries;
      for (const auto& [id, n] : c) {
        auto [it, inserted] = index.emplace(id, weight_.size());
        if (inserted) weight_.push_back(static_cast<std::int64_t>(p.weighted[id].cost));
        entries.push_back({it->second, static_cast<std::int64_t>(n)});
      }
      group.push_back(std::move(entries));
    }
    covers_.push_back(std::move(group));
    pools_.push_back(g.pool);
  }
  for (int pool : {calc::on_body, calc::off_board}) {
    for (const auto& [id, n] : p.base.available[pool]) {
      auto it = index.find(id);
      if (it != index.end()) base_available_.push_back({it->second, pool, static_cast<std::int64_t>(n)});
    }
  }
  for (const RobotType& r : p.types) {
    std::vector<Entry> entries;
    for (const auto& [id, n] : r.supply) {
      auto it = index.find(id);
      if (it != index.end()) entries.push_back({it->second, static_cast<std::int64_t>(n)});
    }
    supply_.push_back(std::move(entries));
  }
}

std::vector<std::array<std::int64_t, 2>> TeamPricer::excess(const Team& team, const calc::Assignment& x) const {
  // As DenseCovering::measure_of with no measure extra: the base problem has nothing available, the team
  // brings its bodies' supply on board.
  std::vector<std::array<std::int64_t, 2>> used(weight_.size(), {0, 0});
  for (std::size_t g = 0; g < covers_.size(); ++g) {
    for (std::size_t c = 0; c < covers_[g].size(); ++c) {
      for (const Entry& e : covers_[g][c]) used[e.type][pools_[g]] += e.count * static_cast<std::int64_t>(x[g][c]);
    }
  }
  for (const auto& [type, pool, n] : base_available_) used[type][pool] -= n;
  for (std::size_t r = 0; r < supply_.size(); ++r) {
    for (const Entry& e : supply_[r]) used[e.type][calc::on_body] -= e.count * static_cast<std::int64_t>(team[r]);
  }
  return used;
}

std::uint64_t TeamPricer::additions_cost(const Team& team, const calc::Assignment& x) const {
  const std::vector<std::array<std::int64_t, 2>> used = excess(team, x);
  std::int64_t sum = 0;
  for (std::size_t t = 0; t < used.size(); ++t) {
    sum += weight_[t] * (std::max<std::int64_t>(0, used[t][0]) + std::max<std::int64_t>(0, used[t][1]));
  }
  return static_cast<std::uint64_t>(sum);
}

namespace {
// Passes over every (group, from, to) move; each pass that moves nothing ends the descent early.
constexpr int most_passes = 8;
}  // namespace

std::uint64_t TeamPricer::improve(const Team& team, calc::Assignment& x) const {
  std::vector<std::array<std::int64_t, 2>> used = excess(team, x);
  auto added = [&](std::size_t type, int pool) { return weight_[type] * std::max<std::int64_t>(0, used[type][pool]); };
  // The change in cost of moving one agent of group g from cover a to cover b: applied, priced on the
  // types it touches (each once), and undone when it does not pay.
  std::vector<std::size_t> touched;
  std::vector<char> seen(weight_.size(), 0);
  auto move = [&](std::size_t g, std::size_t a, std::size_t b, std::int64_t sign) {
    const int pool = pools_[g];
    for (const Entry& e : covers_[g][a]) used[e.type][pool] -= sign * e.count;
    for (const Entry& e : covers_[g][b]) used[e.type][pool] += sign * e.count;
  };
  for (int pass = 0; pass < most_passes; ++pass) {
    bool moved = false;
    for (std::size_t g = 0; g < covers_.size(); ++g) {
      const int pool = pools_[g];
      for (std::size_t a = 0; a < covers_[g].size(); ++a) {
        // Taking an agent off a cover saves only where that cover's types are added: elsewhere no move
        // from it can pay, and skipping it keeps a pass near linear in the covers once few are added.
        auto adds = [&](std::size_t c) {
          return std::any_of(covers_[g][c].begin(), covers_[g][c].end(),
                             [&](const Entry& e) { return used[e.type][pool] > 0; });
        };
        if (x[g][a] == 0 || !adds(a)) continue;
        for (std::size_t b = 0; b < covers_[g].size() && x[g][a] > 0; ++b) {
          if (a == b) continue;
          touched.clear();
          for (const auto* c : {&covers_[g][a], &covers_[g][b]}) {
            for (const Entry& e : *c) {
              if (seen[e.type]) continue;
              seen[e.type] = 1;
              touched.push_back(e.type);
            }
          }
          std::int64_t before = 0;
          for (std::size_t t : touched) before += added(t, pool);
          // Keep moving while it pays: a cover that frees one agent's worth often frees several.
          while (x[g][a] > 0) {
            move(g, a, b, 1);
            std::int64_t after = 0;
            for (std::size_t t : touched) after += added(t, pool);
            if (after >= before) {
              move(g, a, b, -1);
              break;
            }
            before = after;
            --x[g][a];
            ++x[g][b];
            moved = true;
          }
          for (std::size_t t : touched) seen[t] = 0;
        }
      }
    }
    if (!moved) break;
  }
  std::int64_t sum = 0;
  for (std::size_t t = 0; t < used.size(); ++t) sum += added(t, 0) + added(t, 1);
  return static_cast<std::uint64_t>(sum);
}

}  // namespace iinv::design
