#include "prover/search.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <set>

#include "prover/branching.hpp"
#include "prover/lp_relaxation.hpp"

namespace iinv::prover {

using calc::Assignment;
using calc::BoundNode;
using calc::CountInterval;
using calc::DenseCovering;
using calc::PartialAssignment;

namespace {

// A node's bound, the prices that give it (for the certificate's leaf), and the LP's counts, which guide
// the cut and the rounding. Least-cost measures use the LP; "does R suffice?" keeps the counting bound and
// its cuts, whose small trees the kernel's tests pin down.
struct NodeBound {
  std::uint64_t bound = 0;
  calc::ResourceCounts prices;
  std::vector<std::vector<double>> x;  // empty without the LP
};

class Bounder {
 public:
  explicit Bounder(const DenseCovering& dense) : dense_(dense) {
    if (!dense.unit_weights()) lp_.emplace(dense);
  }

  NodeBound evaluate(const PartialAssignment& partial) {
    NodeBound out;
    if (lp_) {
      LpSolution s = lp_->solve(partial);
      if (s.solved) {
        out.prices = std::move(s.prices);
        out.x = std::move(s.x);
      }
    }
    out.bound = dense_.lower_bound(partial, out.prices);
    return out;
  }

  bool cut(PartialAssignment& partial, const NodeBound& at, Cut& cut) const {
    return at.x.empty() ? counting_cut(dense_, partial, cut) : lp_cut(dense_.problem(), partial, at.x, cut);
  }

  /// The LP's counts rounded into a complete assignment that agrees with `partial`, if they round to one.
  std::optional<Assignment> rounding(const PartialAssignment& partial, const NodeBound& at) const {
    if (at.x.empty()) return std::nullopt;
    Assignment x = round_to_assignment(dense_.problem(), partial, at.x);
    if (!calc::assignment_shape_ok(dense_.problem(), x)) return std::nullopt;
    return x;
  }

  const DenseCovering& dense() const { return dense_; }

 private:
  const DenseCovering& dense_;
  std::optional<LpRelaxation> lp_;
};

// The cut's children in the order to explore them: the preferred child first (an installation or a
// better incumbent is found sooner), then the rest in increasing order.
std::vector<CountInterval> exploration_order(const Cut& cut) {
  std::vector<CountInterval> order = cut.children;
  const auto p = static_cast<std::ptrdiff_t>(cut.preferred);
  std::rotate(order.begin(), order.begin() + p, order.begin() + p + 1);
  return order;
}

class LowerBoundSearch {
 public:
  LowerBoundSearch(const DenseCovering& dense, std::uint64_t threshold, Budget& budget, std::size_t cap)
      : bounder_(dense), threshold_(threshold), budget_(budget), cap_(cap) {}

  LowerBoundProof run() {
    PartialAssignment partial(bounder_.dense().problem().groups.size());
    LowerBoundProof out;
    out.tree = explore(partial);
    if (found_) {
      out.status = LowerBoundProof::Status::counterexample;
      out.counterexample = counterexample_;
    } else if (stopped_) {
      out.status = LowerBoundProof::Status::budget;
    } else {
      out.status = LowerBoundProof::Status::proved;
    }
    return out;
  }

 private:
  BoundNode explore(PartialAssignment& partial) {
    BoundNode node;
    if (found_ || stopped_) return node;
    if (!budget_.spend() || ++size_ > cap_) {
      stopped_ = true;
      return node;
    }
    const DenseCovering& dense = bounder_.dense();
    NodeBound at = bounder_.evaluate(partial);
    node.bound = at.bound;
    if (node.bound >= threshold_) {
      // A leaf carries its prices only when counting alone falls short: certificates stay small.
      if (dense.lower_bound(partial) < node.bound) node.prices = std::move(at.prices);
      return node;
    }
    if (auto x = bounder_.rounding(partial, at); x && dense.value(*x) < threshold_) {
      found_ = true;
      counterexample_ = std::move(*x);
      return node;
    }
    Cut cut;
    if (!bounder_.cut(partial, at, cut)) {
      found_ = true;
      counterexample_ = complete_assignment(dense.problem(), partial);
      return node;
    }
    node.leaf = false;
    node.group = cut.variable.group;
    node.cover = cut.variable.cover;
    for (CountInterval child : exploration_order(cut)) {
      set_variable(partial, cut.variable, child);
      node.children.push_back(calc::BoundChild{child, explore(partial)});
      unset_variable(partial, cut.variable);
      if (found_ || stopped_) break;
    }
    // Stored in increasing order, as the kernel checks them.
    std::sort(node.children.begin(), node.children.end(),
              [](const calc::BoundChild& a, const calc::BoundChild& b) { return a.range.lo < b.range.lo; });
    return node;
  }

  Bounder bounder_;
  std::uint64_t threshold_;
  Budget& budget_;
  std::size_t cap_;
  std::size_t size_ = 0;
  bool found_ = false;
  bool stopped_ = false;
  Assignment counterexample_;
};

// Each agent in turn takes the cover whose instances cost least now: a quick first incumbent.
Assignment greedy(const DenseCovering& dense) {
  const calc::CoveringProblem& p = dense.problem();
  PartialAssignment partial(p.groups.size());
  Variable v;
  while (next_variable(p, partial, v)) {
    std::uint64_t best_value = std::numeric_limits<std::uint64_t>::max();
    CountInterval best{0, 0};
    // Try all-in and none for this cover; that keeps greedy linear in the number of covers.
    for (std::uint64_t value : {v.range.hi, v.range.lo}) {
      set_variable(partial, v, {value, value});
      Assignment x = complete_assignment(p, partial);
      const std::uint64_t val = dense.value(x);
      unset_variable(partial, v);
      if (val < best_value) { best_value = val; best = {value, value}; }
    }
    set_variable(partial, v, best);
  }
  return complete_assignment(p, partial);
}

class Minimizer {
 public:
  Minimizer(const calc::ResourceTable& resources, const DenseCovering& dense, Budget& budget, std::size_t cap)
      : resources_(resources), bounder_(dense), budget_(budget), cap_(cap) {}

  Optimum run() {
    Optimum out;
    const DenseCovering& dense = bounder_.dense();
    best_witness_ = greedy(dense);
    best_ = dense.value(best_witness_);
    record(best_witness_, best_);
    PartialAssignment partial(dense.problem().groups.size());
    if (!trivially_optimal()) explore(partial);
    out.complete = !budget_.exhausted;
    out.value = best_;
    out.witness = best_witness_;
    out.alternatives_capped = capped_;
    // Keep the additions minimal under inclusion: a least addition containing another is not minimal.
    for (const calc::ResourceCounts& a : alternatives_) {
      bool minimal = true;
      for (const calc::ResourceCounts& b : alternatives_) {
        if (&a == &b || a == b) continue;
        bool contained = true;
        for (const auto& [id, n] : b) {
          auto it = a.find(id);
          if (it == a.end() || it->second < n) { contained = false; break; }
        }
        if (contained) { minimal = false; break; }
      }
      if (minimal) out.least_additions.push_back(a);
    }
    return out;
  }

 private:
  bool trivially_optimal() const {
    return best_ == 0 && alternatives_.size() == 1 && alternatives_.begin()->empty();
  }

  calc::ResourceCounts additions_of(const Assignment& x) const {
    return calc::without_mechanics(resources_, calc::additions_needed(bounder_.dense().problem(), x));
  }

  void record(const Assignment& x, std::uint64_t value) {
    if (value < best_) {
      best_ = value;
      best_witness_ = x;
      alternatives_.clear();
      capped_ = false;
    }
    if (value == best_ && !capped_) {
      alternatives_.insert(additions_of(x));
      if (alternatives_.size() > cap_) capped_ = true;
    }
  }

  // Ties are explored (to list every least addition) until the list is capped.
  bool prune(std::uint64_t bound) const { return capped_ || trivially_optimal() ? bound >= best_ : bound > best_; }

  void explore(PartialAssignment& partial) {
    if (!budget_.spend() || trivially_optimal()) return;
    const DenseCovering& dense = bounder_.dense();
    const NodeBound at = bounder_.evaluate(partial);
    if (prune(at.bound)) return;
    if (auto x = bounder_.rounding(partial, at)) record(*x, dense.value(*x));
    if (prune(at.bound)) return;
    Cut cut;
    if (!bounder_.cut(partial, at, cut)) {
      record(complete_assignment(dense.problem(), partial), at.bound);
      return;
    }
    for (CountInterval child : exploration_order(cut)) {
      if (budget_.exhausted || trivially_optimal()) return;
      set_variable(partial, cut.variable, child);
      explore(partial);
      unset_variable(partial, cut.variable);
    }
  }

  const calc::ResourceTable& resources_;
  Bounder bounder_;
  Budget& budget_;
  std::size_t cap_;
  std::uint64_t best_ = std::numeric_limits<std::uint64_t>::max();
  Assignment best_witness_;
  std::set<calc::ResourceCounts> alternatives_;
  bool capped_ = false;
};

}  // namespace

LowerBoundProof prove_lower_bound(const DenseCovering& dense, std::uint64_t threshold, Budget& budget,
                                  std::size_t tree_cap) {
  return LowerBoundSearch(dense, threshold, budget, tree_cap).run();
}

Optimum minimize(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                 const calc::Measure& measure, Budget& budget, std::size_t alternative_cap) {
  DenseCovering dense(resources, problem, measure);
  return Minimizer(resources, dense, budget, alternative_cap).run();
}

Feasibility find_installation(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                              const calc::ResourceCounts& extra, Budget& budget) {
  calc::Measure m{extra, true};
  DenseCovering dense(resources, problem, m);
  Feasibility out;
  LowerBoundProof proof = prove_lower_bound(dense, 1, budget);
  switch (proof.status) {
    case LowerBoundProof::Status::counterexample:
      out.status = Feasibility::Status::feasible;
      out.witness = std::move(proof.counterexample);
      break;
    case LowerBoundProof::Status::proved:
      out.status = Feasibility::Status::infeasible;
      out.tree = std::move(proof.tree);
      break;
    case LowerBoundProof::Status::budget: out.status = Feasibility::Status::budget; break;
  }
  return out;
}

}  // namespace iinv::prover
