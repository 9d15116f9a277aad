#pragma once
/// The covering problem behind a reduction A <= B + R (docs/language.md §5), with groups of identical agents,
/// and the counting lower bound that both the prover's search and the kernel's tree check use.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calculus/cover.hpp"
#include "calculus/signature.hpp"

namespace iinv::calc {

enum Pool : int { on_body = 0, off_board = 1 };

/// Agents of A with the same demand, served from the same pool; `count` agents in all.
struct DemandGroup {
  std::vector<std::string> agents;
  std::uint64_t count = 0;
  int pool = on_body;
  Demand demand;
  std::vector<Cover> covers;  // minimal covers over every resource (R may add any), sorted
  /// False when the enumeration stopped short: `covers` is then a list the prover chose, and a lower-bound
  /// tree over it needs left-out prices (priced_covers.hpp) to speak for every assignment.
  bool all_listed = true;
};

struct CoveringProblem {
  std::vector<DemandGroup> groups;
  std::array<ResourceCounts, 2> available;  // B's signature instances, on bodies and off-board
  bool covers_capped = false;               // some group's list is not every minimal cover (!all_listed)
};

/// What is being minimised: sum over resources of weight * max(0, additions - extra),
/// weight = cost (least additions) or 1 (does a given R suffice? then extra = R).
struct Measure {
  ResourceCounts extra;
  bool unit_weights = false;
};

/// How many agents of each group take each of its covers.
using Assignment = std::vector<std::vector<std::uint64_t>>;

/// The decided part of an assignment during search: intervals for a prefix of each group's covers.
struct CountInterval {
  std::uint64_t lo = 0;
  std::uint64_t hi = 0;
};
using PartialAssignment = std::vector<std::vector<CountInterval>>;

/// `cover_cap` bounds each group's enumeration (minimal_covers); groups past it are not all_listed.
/// With a memo (over `resources`), each demand's covers are looked up there.
CoveringProblem make_covering_problem(const ResourceTable& resources, const SkillTable& skills, const Protocol& a,
                                      const Signature& b, std::size_t cover_cap = 4096, CoverMemo* memo = nullptr);

/// Instances used per pool by a complete assignment.
std::array<ResourceCounts, 2> usage(const CoveringProblem& p, const Assignment& x);
/// Instances that B lacks for a complete assignment (both pools together): the additions it needs.
ResourceCounts additions_needed(const CoveringProblem& p, const Assignment& x);
std::uint64_t measure_value(const ResourceTable& resources, const Measure& m, const ResourceCounts& additions);
/// True when every group's counts are complete and add up.
bool assignment_shape_ok(const CoveringProblem& p, const Assignment& x);

/// Prices of the price bound are whole multiples of 1/price_scale, so its value is exact and the kernel
/// recomputes the very number the prover states.
inline constexpr std::int64_t price_scale = std::int64_t{1} << 20;
/// Certificates hold numbers up to 2^40, so no price numerator goes above it (a lower price is still valid).
inline constexpr std::int64_t largest_price = std::int64_t{1} << 40;

/// Dense form of a problem and a measure, for fast bounds. Types are the resources any cover names.
class DenseCovering {
 public:
  DenseCovering(const ResourceTable& resources, const CoveringProblem& problem, const Measure& measure);

  /// A lower bound on the measure of every complete assignment that agrees with `partial`: the larger of
  /// the counting bound (exact when `partial` fixes every count; see covering.cpp) and the price bound at
  /// `prices` (numerators over price_scale; see covering_price_bound.cpp). Any prices within
  /// price_limits() give a true bound, so the prover may find them however it likes.
  std::uint64_t lower_bound(const PartialAssignment& partial, const ResourceCounts& prices = {}) const;
  /// The price bound alone (at most lower_bound): for a search whose prices nearly always beat counting,
  /// where counting costs more than finding the prices.
  std::uint64_t price_bound(const PartialAssignment& partial, const ResourceCounts& prices) const;
  /// What the price bound computes from the prices alone: every cover's price, and the free supply's. A
  /// search prices most nodes with their parent's prices, so it builds this once for many nodes.
  class PriceTable {
   public:
    const ResourceCounts& prices() const { return prices_; }

   private:
    friend class DenseCovering;
    __extension__ using Sum = __int128;  // as the bound adds up prices times counts
    ResourceCounts prices_;
    bool usable_ = false;  // prices the bound accepts (price_error is empty)
    Sum supply_ = 0;
    std::vector<std::vector<Sum>> cover_;  // group -> cover -> price
  };
  PriceTable price_table(const ResourceCounts& prices) const;
  /// price_bound(partial, table.prices()), the same number.
  std::uint64_t price_bound(const PartialAssignment& partial, const PriceTable& table) const;
  /// Prices for the price bound found by `iterations` steps of a subgradient ascent from `start`: cheap,
  /// near the LP's duals but not always at them. The prover's choice; nothing is proved with the method.
  ResourceCounts ascent_prices(const PartialAssignment& partial, const ResourceCounts& start, int iterations) const;
  /// Why `prices` cannot serve the price bound (a type no cover names, or a price above its weight), or "".
  std::string price_error(const ResourceCounts& prices) const;
  std::uint64_t value(const Assignment& x) const;
  const CoveringProblem& problem() const { return problem_; }
  bool unit_weights() const { return unit_weights_; }

  /// The dense view, for the prover's LP relaxation. Types are numbered 0..types().size()-1.
  struct Entry {
    std::size_t type;
    std::int64_t count;
  };
  const std::vector<ResourceId>& types() const { return types_; }
  /// The dense type of a resource, if some cover uses it.
  std::optional<std::size_t> type_of(ResourceId id) const;
  const std::vector<Entry>& cover_entries(std::size_t group, std::size_t cover) const { return covers_[group][cover]; }
  /// Instances of a type that cost nothing: B's in both pools, plus the measure's extra.
  std::int64_t free_supply(std::size_t type) const;
  std::int64_t weight(std::size_t type) const { return weight_[type]; }
  /// The highest price numerator the prover may give a type: its weight, within largest_price.
  std::int64_t price_limit(std::size_t type) const;
  /// Counts in `range` of cover `cover` of `group` at which an instance type of that cover runs out of room
  /// (B's spare instances plus unspent extra, given the other decided low ends): where the bound's slope in
  /// that count changes. Search hints only; nothing is proved with them.
  std::vector<std::uint64_t> breakpoints(const PartialAssignment& partial, std::size_t group, std::size_t cover,
                                         CountInterval range) const;

 private:
  std::int64_t measure_of(const std::vector<std::array<std::int64_t, 2>>& used) const;
  std::int64_t counting_bound(const PartialAssignment& partial) const;
  std::int64_t priced_bound(const PartialAssignment& partial, const ResourceCounts& prices) const;
  std::int64_t priced_dense(const PartialAssignment& partial, const std::vector<std::int64_t>& price,
                            std::vector<std::array<std::int64_t, 2>>* units) const;
  void fill_table(const std::vector<std::int64_t>& price, PriceTable& table) const;
  std::int64_t priced_dense(const PartialAssignment& partial, const PriceTable& table,
                            std::vector<std::array<std::int64_t, 2>>* units) const;
  std::int64_t class_increment(const std::vector<std::array<std::int64_t, 2>>& used, int pool,
                               const std::vector<std::vector<Entry>>& group_covers,
                               const std::vector<std::size_t>& class_covers, const std::vector<std::int64_t>& common,
                               std::int64_t agents) const;

  const CoveringProblem& problem_;
  std::vector<std::array<std::int64_t, 2>> available_;
  std::vector<std::int64_t> weight_;
  std::vector<std::int64_t> extra_;
  std::vector<std::vector<std::vector<Entry>>> covers_;  // group -> cover -> entries
  std::vector<ResourceId> types_;
  bool unit_weights_ = false;
};

}  // namespace iinv::calc
