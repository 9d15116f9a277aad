#include "calculus/hitting_space.hpp"

#include <algorithm>

#include <boost/container/flat_map.hpp>

namespace iinv::calc {

HittingSpace::HittingSpace(const ResourceTable& resources, const std::vector<ResourceId>& demands,
                           const ResourceCounts* allowed)
    : servers_(demands.size()), times_served_(demands.size(), 0), servers_left_(demands.size(), 0) {
  // A sorted vector, not a tree: a demand has a few servers, and this is built for every cover search.
  boost::container::flat_map<ResourceId, std::size_t> index;
  for (std::size_t d = 0; d < demands.size(); ++d) {
    for (ResourceId s : resources.servers_of(demands[d])) {
      const Resource& r = resources[s];
      if (r.exclusive || r.kind == Kind::mechanics || (allowed && allowed->count(s) == 0)) continue;
      auto [it, inserted] = index.emplace(s, candidates_.size());
      if (inserted) {
        candidates_.push_back(s);
        served_by_.emplace_back();
      }
      servers_[d].push_back(it->second);
      served_by_[it->second].push_back(d);
    }
    servers_left_[d] = servers_[d].size();
  }
  forbidden_.assign(candidates_.size(), false);
}

void HittingSpace::sort_servers_by(const std::vector<std::uint64_t>& key) {
  for (auto& list : servers_) {
    std::stable_sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  }
}

void HittingSpace::choose(std::size_t c) {
  for (std::size_t d : served_by_[c]) ++times_served_[d];
}
void HittingSpace::unchoose(std::size_t c) {
  for (std::size_t d : served_by_[c]) --times_served_[d];
}
void HittingSpace::forbid(std::size_t c) {
  forbidden_[c] = true;
  for (std::size_t d : served_by_[c]) --servers_left_[d];
}
void HittingSpace::allow(std::size_t c) {
  forbidden_[c] = false;
  for (std::size_t d : served_by_[c]) ++servers_left_[d];
}

HittingSpace::Branch HittingSpace::branch() const {
  Branch b;
  b.all_served = true;
  std::size_t fewest = 0;
  for (std::size_t d = 0; d < servers_.size(); ++d) {
    if (times_served_[d] > 0) continue;
    if (servers_left_[d] == 0) return Branch{false, true, d};
    if (b.all_served || servers_left_[d] < fewest) {
      b.all_served = false;
      b.demand = d;
      fewest = servers_left_[d];
    }
  }
  return b;
}

bool HittingSpace::each_serves_alone(const std::vector<std::size_t>& chosen) const {
  return std::all_of(chosen.begin(), chosen.end(), [&](std::size_t c) {
    return std::any_of(served_by_[c].begin(), served_by_[c].end(),
                       [&](std::size_t d) { return times_served_[d] == 1; });
  });
}

std::vector<ResourceId> HittingSpace::chosen_set(const std::vector<std::size_t>& chosen) const {
  std::vector<ResourceId> set;
  set.reserve(chosen.size());
  for (std::size_t c : chosen) set.push_back(candidates_[c]);
  std::sort(set.begin(), set.end());
  return set;
}

}  // namespace iinv::calc
