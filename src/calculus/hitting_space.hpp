#pragma once
/// The search space shared by the cover enumeration and the signature's least cover: shared demands to be
/// hit by shared servers, with the servers chosen and those forbidden so far. Internal to the calculus.
#include <optional>
#include <vector>

#include "calculus/resources.hpp"

namespace iinv::calc {

class HittingSpace {
 public:
  /// Candidates are the shared, non-mechanics servers of some demand (only those `allowed` holds, when given).
  HittingSpace(const ResourceTable& resources, const std::vector<ResourceId>& demands, const ResourceCounts* allowed);

  std::size_t demand_count() const { return servers_.size(); }
  ResourceId candidate(std::size_t c) const { return candidates_[c]; }
  /// The resources of the chosen candidates, sorted: a cover as the calculus lists it.
  std::vector<ResourceId> chosen_set(const std::vector<std::size_t>& chosen) const;
  /// Candidates serving demand d, in the order given at construction (cheapest first for the least cover).
  const std::vector<std::size_t>& servers(std::size_t d) const { return servers_[d]; }
  const std::vector<std::size_t>& served_by(std::size_t c) const { return served_by_[c]; }
  void sort_servers_by(const std::vector<std::uint64_t>& key);

  void choose(std::size_t c);
  void unchoose(std::size_t c);
  void forbid(std::size_t c);
  void allow(std::size_t c);
  bool forbidden(std::size_t c) const { return forbidden_[c]; }
  bool served(std::size_t d) const { return times_served_[d] > 0; }

  /// Where to branch next: the unserved demand with the fewest servers left (not forbidden).
  struct Branch {
    bool all_served = false;
    bool dead = false;  // some unserved demand has no server left
    std::size_t demand = 0;
  };
  Branch branch() const;
  /// True when every chosen server still serves some demand that no other chosen server serves: the chosen set
  /// can still grow into a minimal one.
  bool each_serves_alone(const std::vector<std::size_t>& chosen) const;

 private:
  std::vector<ResourceId> candidates_;
  std::vector<std::vector<std::size_t>> servers_;    // demand -> candidates
  std::vector<std::vector<std::size_t>> served_by_;  // candidate -> demands
  std::vector<std::size_t> times_served_;
  std::vector<std::size_t> servers_left_;
  std::vector<bool> forbidden_;
};

}  // namespace iinv::calc
