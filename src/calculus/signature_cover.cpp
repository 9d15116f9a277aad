#include <algorithm>
#include <string>
#include <tuple>

#include "calculus/cover.hpp"
#include "calculus/hitting_space.hpp"

namespace iinv::calc {

namespace {

// The least cover's shared part by branch-and-bound: branch on the unserved demand with the fewest servers
// left, cheapest server first, each server forbidden in the branches after its own (every set is reached
// once). The bound adds, to what is chosen, the cheapest server of each of a set of unserved demands no two
// of which share a server: each of them needs a server of its own. Sets equal to the best in cost and count
// are kept (up to the cap) for the tie warning and for the alphabetical tie-break.
class LeastCoverSearch {
 public:
  LeastCoverSearch(const ResourceTable& resources, const std::vector<ResourceId>& shared_demands,
                   const ResourceCounts& inventory, std::vector<std::string> fixed_names)
      : resources_(resources), space_(resources, shared_demands, &inventory), fixed_names_(std::move(fixed_names)) {
    std::vector<std::uint64_t> cost;
    for (std::size_t c = 0; c < candidate_count(); ++c) cost.push_back(resources[space_.candidate(c)].cost);
    space_.sort_servers_by(cost);
    cost_ = std::move(cost);
  }

  void run() {
    std::vector<std::size_t> chosen;
    extend(chosen, 0);
  }

  bool found() const { return !best_sets_.empty(); }
  bool stopped() const { return stopped_; }
  /// The best sets, alphabetically first first.
  std::vector<std::vector<ResourceId>> best_sets() const {
    std::vector<std::pair<std::vector<std::string>, std::vector<ResourceId>>> keyed;
    for (const auto& set : best_sets_) keyed.emplace_back(names_of(set), set);
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::vector<ResourceId>> out;
    out.reserve(keyed.size());
    for (auto& [names, set] : keyed) out.push_back(std::move(set));
    return out;
  }

 private:
  std::size_t candidate_count() const {
    std::size_t n = 0;
    for (std::size_t d = 0; d < space_.demand_count(); ++d) {
      for (std::size_t c : space_.servers(d)) n = std::max(n, c + 1);
    }
    return n;
  }

  // The whole cover's names: the tie-break compares sorted lists that include the exclusive part.
  std::vector<std::string> names_of(const std::vector<ResourceId>& set) const {
    std::vector<std::string> names = fixed_names_;
    for (ResourceId id : set) names.push_back(resources_[id].name);
    std::sort(names.begin(), names.end());
    return names;
  }

  // (cost, count) of the cheapest completion's lower bound.
  std::pair<std::uint64_t, std::size_t> bound(std::uint64_t cost, std::size_t count) {
    marked_.assign(cost_.size(), false);
    for (std::size_t d = 0; d < space_.demand_count(); ++d) {
      if (space_.served(d)) continue;
      bool independent = true;
      std::uint64_t cheapest = UINT64_MAX;
      for (std::size_t c : space_.servers(d)) {
        if (space_.forbidden(c)) continue;
        if (marked_[c]) independent = false;
        cheapest = std::min(cheapest, cost_[c]);
      }
      if (!independent) continue;
      for (std::size_t c : space_.servers(d)) marked_[c] = true;
      cost += cheapest;
      ++count;
    }
    return {cost, count};
  }

  bool worse_than_best(std::pair<std::uint64_t, std::size_t> key) const { return found() && key > best_; }

  void record(const std::vector<std::size_t>& chosen, std::uint64_t cost) {
    const std::pair<std::uint64_t, std::size_t> key{cost, chosen.size()};
    std::vector<ResourceId> set = space_.chosen_set(chosen);
    if (!found() || key < best_) {
      best_ = key;
      best_sets_.clear();
    }
    if (key == best_ && best_sets_.size() <= signature_tie_cap) best_sets_.push_back(std::move(set));
  }

  void extend(std::vector<std::size_t>& chosen, std::uint64_t cost) {
    if (stopped_) return;
    if (++nodes_ > signature_search_cap) {
      stopped_ = true;
      return;
    }
    const HittingSpace::Branch next = space_.branch();
    if (next.dead) return;
    if (next.all_served) {
      record(chosen, cost);
      return;
    }
    if (worse_than_best(bound(cost, chosen.size()))) return;
    std::vector<std::size_t> forbidden_here;
    for (std::size_t c : space_.servers(next.demand)) {
      if (space_.forbidden(c)) continue;
      space_.choose(c);
      chosen.push_back(c);
      if (space_.each_serves_alone(chosen)) extend(chosen, cost + cost_[c]);
      chosen.pop_back();
      space_.unchoose(c);
      if (stopped_) break;
      space_.forbid(c);
      forbidden_here.push_back(c);
    }
    for (std::size_t c : forbidden_here) space_.allow(c);
  }

  const ResourceTable& resources_;
  HittingSpace space_;
  std::vector<std::string> fixed_names_;
  std::vector<std::uint64_t> cost_;
  std::vector<bool> marked_;
  std::pair<std::uint64_t, std::size_t> best_{0, 0};
  std::vector<std::vector<ResourceId>> best_sets_;
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
};

}  // namespace

SignatureCover signature_cover(const ResourceTable& resources, const Demand& demand, const ResourceCounts& inventory) {
  SignatureCover out;
  Cover exclusive_part;
  std::vector<ResourceId> shared;
  // Only what the robot carries (counts of zero are never stored).
  for (const auto& [id, n] : demand.units) {
    if (n == 0) continue;
    if (resources[id].exclusive) {
      if (!inventory.count(id) || inventory.at(id) < n) out.missing.push_back(id);
      exclusive_part[id] = n;
      continue;
    }
    const auto& servers = resources.servers_of(id);
    if (!std::any_of(servers.begin(), servers.end(),
                     [&](ResourceId s) { return inventory.count(s) > 0 && !resources[s].exclusive; })) {
      out.missing.push_back(id);
    }
    shared.push_back(id);
  }
  if (!out.missing.empty()) return out;
  std::vector<std::string> exclusive_names;
  for (const auto& [id, n] : exclusive_part) exclusive_names.insert(exclusive_names.end(), n, resources[id].name);
  LeastCoverSearch search(resources, shared, inventory, std::move(exclusive_names));
  search.run();
  out.proved = !search.stopped();
  if (!search.found()) return out;
  auto cover_of = [&](const std::vector<ResourceId>& set) {
    Cover c = exclusive_part;
    for (ResourceId s : set) c[s] = 1;
    return c;
  };
  const std::vector<std::vector<ResourceId>> best = search.best_sets();
  out.cover = cover_of(best.front());
  for (std::size_t i = 1; i < best.size() && out.tied.size() < signature_tie_cap; ++i)
    out.tied.push_back(cover_of(best[i]));
  return out;
}

}  // namespace iinv::calc
