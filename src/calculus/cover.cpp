#include "calculus/cover.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <tuple>

namespace iinv::calc {

bool covers(const ResourceTable& resources, const Cover& cover, const Demand& demand) {
  for (const auto& [id, n] : demand.units) {
    if (resources[id].exclusive) {
      auto it = cover.find(id);
      if (it == cover.end() || it->second < n) return false;
      continue;
    }
    bool served = false;
    for (const auto& [server, m] : cover) {
      if (m > 0 && !resources[server].exclusive && resources.serves(server, id)) served = true;
    }
    if (!served) return false;
  }
  return true;
}

namespace {

// Enumerates hitting sets: pick the first shared demand not yet served, try each server of it.
class CoverEnumerator {
 public:
  CoverEnumerator(const ResourceTable& resources, std::vector<ResourceId> shared_demands,
                  const ResourceCounts* allowed, std::size_t cap)
      : resources_(resources), demands_(std::move(shared_demands)), allowed_(allowed), cap_(cap) {}

  void run() {
    std::vector<ResourceId> chosen;
    extend(chosen);
  }

  std::set<std::vector<ResourceId>> found;
  bool capped = false;

 private:
  bool usable(ResourceId s) const {
    const Resource& r = resources_[s];
    return !r.exclusive && r.kind != Kind::mechanics && (!allowed_ || allowed_->count(s) > 0);
  }

  bool served(const std::vector<ResourceId>& chosen, ResourceId d) const {
    return std::any_of(chosen.begin(), chosen.end(), [&](ResourceId s) { return resources_.serves(s, d); });
  }

  bool minimal(const std::vector<ResourceId>& chosen) const {
    for (std::size_t skip = 0; skip < chosen.size(); ++skip) {
      bool all = true;
      for (ResourceId d : demands_) {
        bool ok = false;
        for (std::size_t i = 0; i < chosen.size() && !ok; ++i) ok = i != skip && resources_.serves(chosen[i], d);
        if (!ok) { all = false; break; }
      }
      if (all) return false;
    }
    return true;
  }

  // Backtracking on one vector: a copy per branch was most of the allocations of a check.
  void extend(std::vector<ResourceId>& chosen) {
    if (capped) return;
    auto next = std::find_if(demands_.begin(), demands_.end(), [&](ResourceId d) { return !served(chosen, d); });
    if (next == demands_.end()) {
      std::vector<ResourceId> set = chosen;
      std::sort(set.begin(), set.end());
      if (minimal(set)) {
        found.insert(std::move(set));
        if (found.size() >= cap_) capped = true;
      }
      return;
    }
    for (ResourceId s : resources_.servers_of(*next)) {
      if (!usable(s)) continue;
      chosen.push_back(s);
      extend(chosen);
      chosen.pop_back();
    }
  }

  const ResourceTable& resources_;
  std::vector<ResourceId> demands_;
  const ResourceCounts* allowed_;
  std::size_t cap_;
};

}  // namespace

CoverList minimal_covers(const ResourceTable& resources, const Demand& demand, const ResourceCounts* allowed,
                         std::size_t cap) {
  Cover exclusive_part;
  std::vector<ResourceId> shared;
  for (const auto& [id, n] : demand.units) {
    if (n == 0) continue;
    if (resources[id].exclusive) {
      if (allowed && allowed->count(id) == 0) return {};
      exclusive_part[id] = n;
    } else {
      shared.push_back(id);
    }
  }
  CoverEnumerator e(resources, shared, allowed, cap);
  e.run();
  CoverList out;
  out.capped = e.capped;
  for (const auto& set : e.found) {
    Cover c = exclusive_part;
    for (ResourceId s : set) c[s] = 1;
    out.covers.push_back(std::move(c));
  }
  std::sort(out.covers.begin(), out.covers.end());
  return out;
}

SignatureCover signature_cover(const ResourceTable& resources, const Demand& demand, const ResourceCounts& inventory) {
  SignatureCover out;
  // Only what the robot carries (counts of zero are never stored).
  const ResourceCounts* allowed = &inventory;
  for (const auto& [id, n] : demand.units) {
    const bool servable = resources[id].exclusive
                              ? (inventory.count(id) && inventory.at(id) >= n)
                              : std::any_of(resources.servers_of(id).begin(), resources.servers_of(id).end(),
                                            [&](ResourceId s) { return inventory.count(s) > 0 && !resources[s].exclusive; });
    if (!servable) out.missing.push_back(id);
  }
  if (!out.missing.empty()) return out;
  const CoverList list = minimal_covers(resources, demand, allowed);
  auto key = [&](const Cover& c) {
    std::vector<std::string> names;
    for (const auto& [id, n] : c) names.insert(names.end(), n, resources[id].name);
    std::sort(names.begin(), names.end());
    return std::make_tuple(total_cost(resources, c), total_count(c), names);
  };
  // Each key once (it copies names): the first least key wins, as a strict `<` scan would pick it.
  using Key = decltype(key(Cover{}));
  std::vector<Key> keys;
  keys.reserve(list.covers.size());
  for (const Cover& c : list.covers) keys.push_back(key(c));
  std::size_t best = keys.size();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (best == keys.size() || keys[i] < keys[best]) best = i;
  }
  if (best < keys.size()) {
    out.cover = list.covers[best];
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (list.covers[i] != *out.cover && std::get<0>(keys[i]) == std::get<0>(keys[best]) &&
          std::get<1>(keys[i]) == std::get<1>(keys[best])) {
        out.tied.push_back(list.covers[i]);
      }
    }
  }
  return out;
}

}  // namespace iinv::calc
