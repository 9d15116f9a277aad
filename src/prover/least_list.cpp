#include "prover/least_list.hpp"

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "prover/branching.hpp"
#include "prover/lp_relaxation.hpp"

namespace iinv::prover {

namespace {

// Bounds on the additions of some resources: lo <= A(x)[id] <= hi.
struct Range {
  std::uint64_t lo = 0;
  std::uint64_t hi = std::numeric_limits<std::uint64_t>::max();
};
using Caps = std::map<calc::ResourceId, Range>;

// Depth-first search for one assignment of value at most `least` whose additions lie within the caps. The
// LP relaxation carries the caps as bounds on its bought instances z[t] (a true relaxation: z = A(x) is
// feasible for it at the objective value(x)), so a branch the caps empty is cut at once. Costs are whole
// numbers, so an LP value above least + 1/2 leaves nothing at `least`.
class CappedSearch {
 public:
  CappedSearch(const calc::ResourceTable& resources, const calc::DenseCovering& dense, std::uint64_t least,
               Budget& budget, LpRelaxation* shared)
      : resources_(resources),
        dense_(dense),
        least_(least),
        budget_(budget),
        own_(shared ? std::nullopt : std::make_optional<LpRelaxation>(dense)),
        lp_(shared ? *shared : *own_),
        search_basis_(lp_.basis()) {}

  /// `start`: an optimal basis of the LP over a box that holds `caps` (or empty). Every box the listing
  /// searches only tightens the box it was cut from (an upper cap, raised lower bounds), so that box's
  /// basis stays dual feasible here and the first LP is a pure dual simplex. Most boxes hold nothing at
  /// `least` and that LP shows it at once. From the last search's basis instead, which may sit at a cap
  /// this box lifts, CLP falls back to its primal simplex: 63 % of the listing's LP time on bench #5.
  std::optional<calc::Assignment> find(const Caps& caps, const std::vector<unsigned char>& start) {
    for (std::size_t t = 0; t < dense_.types().size(); ++t) lp_.bound_additions(t, 0, infinity);
    for (const auto& [id, r] : caps) {
      if (auto t = dense_.type_of(id)) {
        lp_.bound_additions(*t, static_cast<double>(r.lo),
                            r.hi == std::numeric_limits<std::uint64_t>::max() ? infinity : static_cast<double>(r.hi));
      } else if (r.lo > 0) {
        return std::nullopt;  // no cover uses it: its additions are 0
      }
    }
    caps_ = &caps;
    found_.reset();
    box_basis_.clear();
    calc::PartialAssignment partial(dense_.problem().groups.size());
    if (!start.empty()) {
      if (!budget_.spend()) {
        stopped_ = true;
        return std::nullopt;
      }
      lp_.start_from(start);
      const LpSolution root = lp_.solve(partial);
      if (!root.solved) {
        if (!root.infeasible) stopped_ = true;  // a numerical failure proves nothing
        return std::nullopt;
      }
      if (lp_.objective() > static_cast<double>(least_) + 0.5) return std::nullopt;
      box_basis_ = lp_.basis();
      // A box that may hold something is searched from the last search's basis, as before: that optimum
      // lies near the additions last found and rounds to an assignment far more often (searched from
      // `start`, the bench's #4 took 70,000 nodes where it takes 16).
      if (!search_basis_.empty()) lp_.start_from(search_basis_);
    }
    explore(partial);
    search_basis_ = lp_.basis();
    return found_;
  }

  /// An optimal basis of the LP over the last box searched (empty when none was kept).
  const std::vector<unsigned char>& box_basis() const { return box_basis_; }

  bool stopped() const { return stopped_; }

  calc::ResourceCounts additions_of(const calc::Assignment& x) const {
    return calc::without_mechanics(resources_, calc::additions_needed(dense_.problem(), x));
  }

 private:
  static constexpr double infinity = std::numeric_limits<double>::max();

  bool accept(const calc::Assignment& x) const {
    if (!calc::assignment_shape_ok(dense_.problem(), x) || dense_.value(x) > least_) return false;
    const calc::ResourceCounts a = additions_of(x);
    for (const auto& [id, r] : *caps_) {
      auto it = a.find(id);
      const std::uint64_t n = it == a.end() ? 0 : it->second;
      if (n < r.lo || n > r.hi) return false;
    }
    return true;
  }

  // True once found_ is set. A child whose box holds its parent's LP optimum has that optimum too: it is
  // taken over, and the rounding (already tried at the parent) is skipped.
  bool explore(calc::PartialAssignment& partial, const std::shared_ptr<const LpSolution>& parent = nullptr) {
    if (stopped_) return false;
    if (!budget_.spend()) {
      stopped_ = true;
      return false;
    }
    Cut cut;
    const bool complete = !next_variable(dense_.problem(), partial, cut.variable);
    std::shared_ptr<const LpSolution> s;
    if (!complete && parent && optimum_within(*parent, partial)) {
      s = parent;
    } else {
      // Counting only where it is exact and cheap enough to matter: at a complete assignment.
      if (complete && dense_.lower_bound(partial) > least_) return false;
      auto solved = std::make_shared<LpSolution>(lp_.solve(partial));
      if (!solved->solved) {
        if (!solved->infeasible) stopped_ = true;  // a numerical failure proves nothing
        return false;
      }
      if (!parent && box_basis_.empty()) box_basis_ = lp_.basis();
      if (lp_.objective() > static_cast<double>(least_) + 0.5) return false;
      calc::Assignment rounded = round_to_assignment(dense_.problem(), partial, solved->x);
      if (accept(rounded)) {
        found_ = std::move(rounded);
        return true;
      }
      s = std::move(solved);
    }
    if (!lp_cut(dense_.problem(), partial, s->x, cut)) {
      calc::Assignment x = complete_assignment(dense_.problem(), partial);
      if (!accept(x)) return false;
      found_ = std::move(x);
      return true;
    }
    for (calc::CountInterval child : exploration_order(cut)) {
      set_variable(partial, cut.variable, child);
      const bool done = explore(partial, s);
      unset_variable(partial, cut.variable);
      if (done) return true;
      if (stopped_) return false;
    }
    return false;
  }

  const calc::ResourceTable& resources_;
  const calc::DenseCovering& dense_;
  std::uint64_t least_;
  Budget& budget_;
  std::optional<LpRelaxation> own_;
  LpRelaxation& lp_;
  std::vector<unsigned char> search_basis_;  // where the last search ended: the next one starts there
  std::vector<unsigned char> box_basis_;
  const Caps* caps_ = nullptr;
  std::optional<calc::Assignment> found_;
  bool stopped_ = false;
};

// The additions of value `least` within `caps`, other than `r` (found within them), are split by the first
// resource of r (in id order) they have fewer of: branch i holds A[t_i] < r[t_i] and A[t_j] >= r[t_j] for
// j < i. What is left, A >= r everywhere on r, costs least only with zero-cost extras, so contains r and
// is no new minimal addition. The branches are disjoint, so every addition found is new.
class Lister {
 public:
  Lister(CappedSearch& search, std::size_t cap, LeastList& out) : search_(search), cap_(cap), out_(out) {}

  /// `basis`: an optimal basis of the LP over `caps`' box (or empty), for each box cut from it (see find).
  void branch(const Caps& caps, const calc::ResourceCounts& r, const std::vector<unsigned char>& basis) {
    Caps rest = caps;
    for (const auto& [id, n] : r) {
      if (out_.capped || search_.stopped()) return;
      if (n == 0) continue;
      Caps below = rest;
      Range& b = below[id];
      b.hi = std::min(b.hi, n - 1);
      if (b.lo <= b.hi) {
        if (auto x = search_.find(below, basis)) {
          calc::ResourceCounts found = search_.additions_of(*x);
          out_.additions.push_back(found);
          if (out_.additions.size() > cap_) {
            out_.capped = true;
            return;
          }
          const std::vector<unsigned char> below_basis = search_.box_basis();
          branch(below, found, below_basis);
        }
      }
      Range& a = rest[id];
      a.lo = std::max(a.lo, n);
      if (a.lo > a.hi) return;
    }
  }

 private:
  CappedSearch& search_;
  std::size_t cap_;
  LeastList& out_;
};

}  // namespace

LeastList list_least_additions(const calc::ResourceTable& resources, const calc::DenseCovering& dense,
                               std::uint64_t least, const calc::ResourceCounts& first, Budget& budget, std::size_t cap,
                               LpRelaxation* lp, const std::vector<unsigned char>& root_basis) {
  LeastList out;
  out.additions.push_back(first);
  CappedSearch search(resources, dense, least, budget, lp);
  Lister(search, cap, out).branch({}, first, root_basis);
  out.complete = !search.stopped();
  return out;
}

}  // namespace iinv::prover
