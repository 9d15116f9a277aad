#pragma once
/// Covers computed once per program: a wide spec's claims name the same few demands and robots over and
/// over (the shape: 96,000 claims over 200 skills and robots), and each claim's signatures and
/// covering problems recomputed them, a third of the prover's time.
#include <cstddef>
#include <map>
#include <set>
#include <tuple>

#include "calculus/cover.hpp"

namespace iinv::calc {

/// The results of minimal_covers (over every resource) and signature_cover for one resource table,
/// keyed by their arguments: a memo returns what the function returns for the same arguments. Only its
/// user (the prover, elaboration) reads it; the kernel computes every cover itself. Not thread-safe.
class CoverMemo {
 public:
  explicit CoverMemo(const ResourceTable& resources) : resources_(resources) {}
  CoverMemo(const CoverMemo&) = delete;
  CoverMemo& operator=(const CoverMemo&) = delete;

  const ResourceTable& resources() const { return resources_; }
  /// minimal_covers(resources(), demand, nullptr, cap).
  const CoverList& minimal_covers(const Demand& demand, std::size_t cap);
  /// signature_cover(resources(), demand, inventory).
  const SignatureCover& signature_cover(const Demand& demand, const ResourceCounts& inventory);

  /// Entries kept at most per function: past them the memo is cleared, not evicted one by one. A spec with
  /// that many distinct demands gains little from it (the bundled specs' shape, with fresh names per block,
  /// never repeats one), and its memory stays small: at 16,384 entries the memos of elaboration and of the
  /// claims added half a byte per byte of spec to the peak of `iinv check` on that shape.
  static constexpr std::size_t most_entries = 1 << 10;

 private:
  using CoversKey = std::tuple<ResourceCounts, std::set<ResourceId>, std::size_t>;
  using SignatureKey = std::tuple<ResourceCounts, std::set<ResourceId>, ResourceCounts>;
  const ResourceTable& resources_;
  std::map<CoversKey, CoverList> covers_;
  std::map<SignatureKey, SignatureCover> signatures_;
};

/// minimal_covers over every resource, through `memo` when there is one.
CoverList minimal_covers_of(const ResourceTable& resources, const Demand& demand, std::size_t cap, CoverMemo* memo);
/// signature_cover, through `memo` when there is one.
SignatureCover signature_cover_of(const ResourceTable& resources, const Demand& demand, const ResourceCounts& inventory,
                                  CoverMemo* memo);

}  // namespace iinv::calc
