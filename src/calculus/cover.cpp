#include "calculus/cover.hpp"

#include <algorithm>
#include <set>

#include "calculus/hitting_space.hpp"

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

// Enumerates the minimal hitting sets of the shared demands: branch on the unserved demand with the fewest
// servers left; in its i-th branch the servers tried before it are forbidden for the whole subtree, so each
// set is reached once. A chosen server that no longer serves some demand alone can never be part of a
// minimal set again (adding servers only takes such demands away), so its subtree is cut. The walk itself
// is bounded by `cover_walk_cap` steps: a cap on the sets found alone did not bound a walk that finds few.
class CoverEnumerator {
 public:
  CoverEnumerator(const ResourceTable& resources, const std::vector<ResourceId>& shared_demands,
                  const ResourceCounts* allowed, std::size_t cap)
      : space_(resources, shared_demands, allowed), cap_(cap) {}

  void run() {
    std::vector<std::size_t> chosen;
    extend(chosen);
  }

  std::set<std::vector<ResourceId>> found;
  bool capped = false;

 private:
  void extend(std::vector<std::size_t>& chosen) {
    if (++steps_ > cover_walk_cap) capped = true;
    if (capped) return;
    const HittingSpace::Branch next = space_.branch();
    if (next.dead) return;
    if (next.all_served) {
      std::vector<ResourceId> set = space_.chosen_set(chosen);
      found.insert(std::move(set));
      if (found.size() >= cap_) capped = true;
      return;
    }
    std::vector<std::size_t> forbidden_here;
    for (std::size_t c : space_.servers(next.demand)) {
      if (space_.forbidden(c)) continue;
      space_.choose(c);
      chosen.push_back(c);
      if (space_.each_serves_alone(chosen)) extend(chosen);
      chosen.pop_back();
      space_.unchoose(c);
      if (capped) break;
      space_.forbid(c);
      forbidden_here.push_back(c);
    }
    for (std::size_t c : forbidden_here) space_.allow(c);
  }

  HittingSpace space_;
  std::size_t cap_;
  std::uint64_t steps_ = 0;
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

}  // namespace iinv::calc
