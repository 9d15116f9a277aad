#pragma once
/// Certificates (docs/language.md §7): a claim, both sides as elaborated, and the evidence for its verdict.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calculus/bound_tree.hpp"
#include "calculus/channels.hpp"
#include "calculus/claim.hpp"
#include "calculus/priced_covers.hpp"
#include "calculus/protocol.hpp"

namespace iinv::kernel {

/// Version 2 added prices to lower-bound leaves (numerators over calc::price_scale).
inline constexpr int certificate_version = 2;

/// A proof that no assignment reaches below `threshold` under a measure. When some group lists only some of
/// its minimal covers, the tree is over the listed ones and `left_out` shows that the others cannot matter
/// (calc::covers_left_out).
struct TreeEvidence {
  calc::Measure measure;
  std::uint64_t threshold = 0;
  calc::BoundNode tree;
  calc::LeftOutEvidence left_out;
};

/// A demand group as the prover saw it; the kernel recomputes and compares.
struct StatedGroup {
  std::uint64_t count = 0;
  calc::ResourceCounts demand;
  std::vector<calc::Cover> covers;
};

/// Evidence for one direction `from <= to + extra`.
struct DirectionEvidence {
  std::string from;
  std::string to;
  calc::ResourceCounts extra;
  std::vector<StatedGroup> groups;
  std::optional<calc::Assignment> installation;  // holds: counts per group and cover
  std::optional<TreeEvidence> infeasible;        // refuted: measure >= 1 with extra
  std::vector<calc::ChannelAssignment> channel_matching;
  std::uint64_t unmatched_bits = 0;
  // For `minimal`: no cheaper addition works, and no smaller one does either.
  std::optional<TreeEvidence> no_cheaper;
  std::vector<TreeEvidence> no_smaller;  // zero-cost items of R: without each, infeasible
  /// Refutes `minimal`: an installation whose additions cost less than R, or are strictly inside R.
  std::optional<calc::Assignment> better;
};

/// A spec file a certificate was derived from, and the digest of its text then.
struct SourceDigest {
  std::string path;
  std::string digest;
};

struct Certificate {
  calc::ClaimStatement claim;
  calc::ResourceTable resources;
  calc::SkillTable skills;
  std::vector<calc::Protocol> protocols;  // the sides by name
  std::string verdict;                    // "holds" or "refuted"
  std::vector<DirectionEvidence> directions;
  /// Optional binding to its origin (certificate_digest.hpp): the files it came from, and when read from JSON,
  /// the problem digest it stated (empty when it stated none; verify compares it with the JSON it read).
  std::vector<SourceDigest> sources;
  std::string stated_problem_digest;
  const calc::Protocol* protocol(const std::string& name) const;
};

}  // namespace iinv::kernel
