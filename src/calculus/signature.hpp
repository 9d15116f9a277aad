#pragma once
/// Signatures (docs/language.md §5): what each agent's demand actually uses of its robot, arrays counted.
#include <string>
#include <vector>

#include "calculus/cover.hpp"
#include "calculus/cover_memo.hpp"
#include "calculus/protocol.hpp"

namespace iinv::calc {

struct AgentSignature {
  const Agent* agent = nullptr;
  Demand demand;
  Cover cover;              // least-cost cover from the robot's inventory (empty if unmet)
  std::vector<Cover> tied;  // covers that tie on cost and count
  std::vector<ResourceId> missing;
};

struct Signature {
  const Protocol* protocol = nullptr;
  std::vector<AgentSignature> agents;
  /// All on-body instances of the signature (every agent's cover times its count).
  ResourceCounts pool() const;
  std::uint64_t bits_per_round() const;
  std::uint64_t channel_count() const;
  std::uint64_t state_bits(const ResourceTable& resources) const;
};

/// With a memo (over `resources`), each agent's cover is looked up there: the same signature, computed once
/// per demand and inventory.
Signature signature(const ResourceTable& resources, const SkillTable& skills, const Protocol& protocol,
                    CoverMemo* memo = nullptr);

}  // namespace iinv::calc
