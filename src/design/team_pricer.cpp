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

std::uint64_t TeamPricer::additions_cost(const Team& team, const calc::Assignment& x) const {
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
  std::int64_t sum = 0;
  for (std::size_t t = 0; t < used.size(); ++t) {
    sum += weight_[t] * (std::max<std::int64_t>(0, used[t][0]) + std::max<std::int64_t>(0, used[t][1]));
  }
  return static_cast<std::uint64_t>(sum);
}

}  // namespace iinv::design
