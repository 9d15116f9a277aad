#pragma once
/// Resources (docs/language.md §3): kinds, sharing, costs, and the transitive `provides` relation.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calculus/counts.hpp"

namespace iinv::calc {

using SkillId = std::uint32_t;

enum class Kind { sensor, effector, state, computation, communication, clock, mechanics };

/// The spelling of a kind in specs, and back.
const char* kind_name(Kind k);
std::optional<Kind> kind_from_name(const std::string& name);

struct Resource {
  std::string name;
  Kind kind = Kind::sensor;
  bool exclusive = false;
  std::uint64_t bits = 0;
  std::uint64_t cost = 1;
  std::vector<ResourceId> provides;  // direct `provides` list
  std::optional<SkillId> realizes;   // mechanics only
};

// ResourceCounts (counts.hpp): id -> number of instances (or units of demand). Zero counts are not stored.

/// All resources of a program, with the reflexive-transitive closure of `provides`.
class ResourceTable {
 public:
  ResourceId add(Resource r);
  void reserve(std::size_t n) { resources_.reserve(n); }
  /// Must be called after the last add and before serves().
  void close();

  std::size_t size() const { return resources_.size(); }
  const Resource& operator[](ResourceId id) const { return resources_.at(id); }
  /// For elaboration before close(): `realizes` is resolved after skills exist.
  Resource& at(ResourceId id) { return resources_.at(id); }
  std::optional<ResourceId> find(const std::string& name) const;
  const std::vector<Resource>& all() const { return resources_; }

  /// True when one instance of `server` serves a demand for `demanded` (itself or via `provides`).
  bool serves(ResourceId server, ResourceId demanded) const;
  /// Everything that can serve a demand for `demanded`, in id order.
  const std::vector<ResourceId>& servers_of(ResourceId demanded) const { return servers_[demanded]; }

 private:
  std::vector<Resource> resources_;
  std::map<std::string, ResourceId> by_name_;
  // What resource r serves (itself included), sorted: closure_ids_[closure_begin_[r] .. closure_begin_[r + 1]).
  std::vector<std::size_t> closure_begin_;
  std::vector<ResourceId> closure_ids_;
  std::vector<std::vector<ResourceId>> servers_;
};

/// The multiset without its mechanics: they are geometry, free, never counted (docs/language.md §5).
ResourceCounts without_mechanics(const ResourceTable& table, ResourceCounts counts);

/// Sum of `cost` over a multiset.
std::uint64_t total_cost(const ResourceTable& table, const ResourceCounts& counts);
/// Number of instances in a multiset.
std::uint64_t total_count(const ResourceCounts& counts);
/// `2 x sonar, contact` style rendering, sorted by name.
std::string format_counts(const ResourceTable& table, const ResourceCounts& counts);

}  // namespace iinv::calc
