#include "prover/search.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <set>

#include "prover/branching.hpp"
#include "prover/least_list.hpp"
#include "prover/lp_relaxation.hpp"

namespace iinv::prover {

using calc::Assignment;
using calc::BoundNode;
using calc::CountInterval;
using calc::DenseCovering;
using calc::PartialAssignment;

void Budget::tick() {
  if (deadline && std::chrono::steady_clock::now() >= *deadline) {
    out_of_time = true;
    nodes_left = 0;
  }
  if (cancel && cancel->load(std::memory_order_relaxed)) {
    cancelled = true;
    nodes_left = 0;
  }
  if (observer) observer->on_tick(*this);
}

namespace {

// A node's bound, the prices that give it (for the certificate's leaf), and the LP's counts, which guide
// the cut and the rounding. The cheap bounds come first: counting, then the parent's prices (valid at any
// node, and often enough for a child that the parent's optimum does not fit). Then fresh prices: on a
// problem with many cover counts from the LP (built on first use), on a small one from a short
// subgradient ascent, since most claims' problems are closed before CLP could set up a model. A small
// "does R suffice?" problem keeps the counting bound and its cuts alone (its trees stay the small ones
// the kernel's tests pin down); a large one uses the LP too.
struct NodeBound {
  std::uint64_t bound = 0;
  calc::ResourceCounts prices;
  /// The LP's optimum at this node or an ancestor whose optimum lies in this node's box; null without the LP.
  std::shared_ptr<const LpSolution> lp;
  bool inherited = false;  // the parent's bound and LP optimum, taken over unchanged
};

class Bounder {
 public:
  Bounder(const DenseCovering& dense, std::size_t lp_from_counts) : dense_(dense) {
    std::size_t counts = 0;
    for (const calc::DemandGroup& g : dense.problem().groups) counts += g.covers.size();
    use_lp_ = counts >= lp_from_counts;
  }

  /// The node's bound; dearer bounds are tried only while the bound is below `enough`.
  NodeBound evaluate(const PartialAssignment& partial, std::uint64_t enough, const NodeBound* parent) {
    NodeBound out;
    if (use_lp_ && parent && parent->lp && optimum_within(*parent->lp, partial) && has_choice(partial)) {
      // The parent's LP optimum lies in this node's box, so it is this node's LP optimum too, and the
      // parent's bound holds for this smaller set of assignments. A walk that fixes a group's zero covers
      // one by one then costs neither an LP solve nor a counting bound. (Not at a complete assignment,
      // whose bound must be its exact value; nor is such a node ever a leaf, the parent's bound being
      // below what a leaf needs.)
      out.bound = parent->bound;
      out.lp = parent->lp;
      out.inherited = true;
      return out;
    }
    // With the LP the counting bound comes only at a complete assignment, where it is the exact value:
    // elsewhere the LP's prices nearly always bound higher, and on large problems counting (which sorts
    // each class's increments) costs more than a warm-started LP solve.
    // Before the LP is built (at the root), counting is tried once whatever the node when a threshold is
    // set: on a large "does R suffice?" problem it nearly always refutes at the root, in a fraction of the
    // time that building the LP takes.
    const bool counting =
        !use_lp_ || !has_choice(partial) || (!lp_ && enough != std::numeric_limits<std::uint64_t>::max());
    if (counting) out.bound = dense_.lower_bound(partial);
    if (out.bound >= enough || (dense_.unit_weights() && !use_lp_)) return out;
    auto consider = [&](calc::ResourceCounts prices) {
      const std::uint64_t b =
          counting ? dense_.lower_bound(partial, prices) : dense_.price_bound(partial, table(prices));
      if (b > out.bound) {
        out.bound = b;
        out.prices = std::move(prices);
      }
      return out.bound >= enough;
    };
    const calc::ResourceCounts* inherited = parent ? (parent->lp ? &parent->lp->prices : &parent->prices) : nullptr;
    if (inherited && !inherited->empty() && consider(*inherited)) return out;
    if (!use_lp_) {
      // The root's prices come from a long ascent; a node continues from its parent's, or the root's.
      if (!root_prices_) {
        root_prices_ = dense_.ascent_prices(partial, {}, root_iterations);
        consider(*root_prices_);
      } else {
        consider(dense_.ascent_prices(partial, parent && !parent->prices.empty() ? parent->prices : *root_prices_,
                                      node_iterations));
      }
      return out;
    }
    if (parent && parent->lp && optimum_within(*parent->lp, partial)) {
      out.lp = parent->lp;  // this node's LP optimum too, as above
      return out;
    }
    if (!lp_) lp_.emplace(dense_);
    auto s = std::make_shared<LpSolution>(lp_->solve(partial));
    if (s->solved && !parent && root_basis_.empty()) root_basis_ = lp_->basis();
    if (!s->solved) {
      if (!counting) out.bound = std::max(out.bound, dense_.lower_bound(partial));
      return out;
    }
    consider(s->prices);
    out.lp = std::move(s);
    return out;
  }

  bool has_choice(const PartialAssignment& partial) const {
    Variable v;
    return next_variable(dense_.problem(), partial, v);
  }

  bool cut(PartialAssignment& partial, const NodeBound& at, Cut& cut) const {
    return !at.lp ? counting_cut(dense_, partial, cut) : lp_cut(dense_.problem(), partial, at.lp->x, cut);
  }

  /// The LP's counts rounded into a complete assignment that agrees with `partial`, if they round to one.
  std::optional<Assignment> rounding(const PartialAssignment& partial, const NodeBound& at) const {
    if (!at.lp || at.inherited) return std::nullopt;  // an inherited optimum was rounded at its node
    Assignment x = round_to_assignment(dense_.problem(), partial, at.lp->x);
    if (!calc::assignment_shape_ok(dense_.problem(), x)) return std::nullopt;
    return x;
  }

  const DenseCovering& dense() const { return dense_; }
  bool uses_lp() const { return use_lp_; }
  /// The LP relaxation, if the search built one (for the R* listing to take over).
  LpRelaxation* lp() { return lp_ ? &*lp_ : nullptr; }
  /// The root LP's optimal basis (empty when the root took no LP solve).
  const std::vector<unsigned char>& root_basis() const { return root_basis_; }

 private:
  // The cover prices of the prices last used: a child is priced with its parent's prices nearly always,
  // and pricing every cover again was most of a large search's time.
  const DenseCovering::PriceTable& table(const calc::ResourceCounts& prices) {
    if (!table_ || table_->prices() != prices) table_ = dense_.price_table(prices);
    return *table_;
  }

  static constexpr int root_iterations = 500;
  static constexpr int node_iterations = 40;
  const DenseCovering& dense_;
  std::optional<DenseCovering::PriceTable> table_;
  bool use_lp_ = false;
  std::optional<LpRelaxation> lp_;
  std::optional<calc::ResourceCounts> root_prices_;
  std::vector<unsigned char> root_basis_;
};

class LowerBoundSearch {
 public:
  LowerBoundSearch(const DenseCovering& dense, std::uint64_t threshold, Budget& budget, std::size_t cap,
                   std::size_t lp_from_counts)
      : bounder_(dense, lp_from_counts), threshold_(threshold), budget_(budget), cap_(cap) {}

  LowerBoundProof run() {
    PartialAssignment partial(bounder_.dense().problem().groups.size());
    LowerBoundProof out;
    out.tree = explore(partial, nullptr);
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
  BoundNode explore(PartialAssignment& partial, const NodeBound* parent) {
    BoundNode node;
    if (found_ || stopped_) return node;
    if (!budget_.spend() || ++size_ > cap_) {
      stopped_ = true;
      return node;
    }
    const DenseCovering& dense = bounder_.dense();
    NodeBound at = bounder_.evaluate(partial, threshold_, parent);
    node.bound = at.bound;
    if (node.bound >= threshold_) {
      // A leaf carries prices only when counting alone falls short. evaluate keeps them only when they beat
      // counting, but with the LP it skips counting, so here counting gets its one chance.
      node.prices = std::move(at.prices);
      if (!node.prices.empty() && bounder_.uses_lp()) {
        if (const std::uint64_t counting = dense.lower_bound(partial); counting >= threshold_) {
          node.bound = counting;
          node.prices.clear();
        }
      }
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
      node.children.push_back(calc::BoundChild{child, explore(partial, &at)});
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
      if (val < best_value) {
        best_value = val;
        best = {value, value};
      }
    }
    set_variable(partial, v, best);
  }
  return complete_assignment(p, partial);
}

class Minimizer {
 public:
  Minimizer(const calc::ResourceTable& resources, const DenseCovering& dense, Budget& budget, std::size_t cap,
            std::size_t lp_from_counts)
      : resources_(resources),
        bounder_(dense, lp_from_counts),
        budget_(budget),
        cap_(cap),
        list_ties_(!bounder_.uses_lp()) {}

  Optimum run() {
    Optimum out;
    const DenseCovering& dense = bounder_.dense();
    // The first incumbent: with the LP, the root's rounding; without it, a greedy one (the greedy costs
    // a full evaluation per count, too much on the problems the LP serves).
    budget_.progress = {"least additions", std::nullopt, 0};
    if (!bounder_.uses_lp()) record(greedy(dense));
    PartialAssignment partial(dense.problem().groups.size());
    if (!trivially_optimal()) explore(partial, nullptr);
    if (best_witness_.empty()) record(greedy(dense));  // the budget ran out before any rounding
    bool list_complete = true;
    if (!list_ties_ && !budget_.exhausted && !trivially_optimal()) {
      // The least cost is proved; the other R* are found by cutting the additions space (least_list.hpp)
      // rather than by walking every assignment that ties, which on large symmetric problems are legion.
      const LeastList list = list_least_additions(resources_, dense, best_, additions_of(best_witness_), budget_, cap_,
                                                  bounder_.lp(), bounder_.root_basis());
      alternatives_ = {list.additions.begin(), list.additions.end()};
      capped_ = list.capped;
      list_complete = list.complete;
    }
    out.searched = true;
    out.complete = !budget_.exhausted && list_complete;
    out.value = best_;
    out.lower_bound = out.complete ? best_ : std::min(best_, open_bound_);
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
          if (it == a.end() || it->second < n) {
            contained = false;
            break;
          }
        }
        if (contained) {
          minimal = false;
          break;
        }
      }
      if (minimal) out.least_additions.push_back(a);
    }
    return out;
  }

 private:
  bool trivially_optimal() const { return best_ == 0 && alternatives_.size() == 1 && alternatives_.begin()->empty(); }

  calc::ResourceCounts additions_of(const Assignment& x) const {
    return calc::without_mechanics(resources_, calc::additions_needed(bounder_.dense().problem(), x));
  }

  void record(const Assignment& x) { record(x, bounder_.dense().value(x)); }
  void record(const Assignment& x, std::uint64_t value) {
    if (value < best_) {
      best_ = value;
      best_witness_ = x;
      budget_.progress.incumbent = value;
      alternatives_.clear();
      capped_ = false;
    }
    if (value == best_ && !capped_) {
      alternatives_.insert(additions_of(x));
      if (alternatives_.size() > cap_) capped_ = true;
    }
  }

  // Ties are explored (to list every least addition) until the list is capped, on the problems whose ties
  // this search lists itself.
  bool prune(std::uint64_t bound) const { return bound >= enough(); }
  std::uint64_t enough() const {
    if (capped_ || !list_ties_ || trivially_optimal() || best_ == std::numeric_limits<std::uint64_t>::max()) {
      return best_;
    }
    return best_ + 1;
  }

  void explore(PartialAssignment& partial, const NodeBound* parent) {
    if (trivially_optimal()) return;
    if (!budget_.spend()) {
      left_open(parent ? parent->bound : 0);
      return;
    }
    NodeBound at = bounder_.evaluate(partial, enough(), parent);
    if (!parent) budget_.progress.bound = at.bound;
    explore_at(partial, at);
  }

  // A subtree the budget did not reach: its parent's bound still holds for it.
  void left_open(std::uint64_t bound) { open_bound_ = std::min(open_bound_, bound); }

  // A node whose bound is known. Children cut by the LP go nearest its value first; children cut by
  // counting are all bounded first and go lowest bound first (ties to larger counts), which finds good
  // incumbents soonest where no LP value points the way.
  void explore_at(PartialAssignment& partial, const NodeBound& at) {
    const DenseCovering& dense = bounder_.dense();
    if (prune(at.bound)) return;
    if (auto x = bounder_.rounding(partial, at)) record(*x);
    if (prune(at.bound)) return;
    Cut cut;
    if (!bounder_.cut(partial, at, cut)) {
      record(complete_assignment(dense.problem(), partial), at.bound);
      return;
    }
    if (at.lp) {
      for (CountInterval child : exploration_order(cut)) {
        if (trivially_optimal()) return;
        if (budget_.exhausted) return left_open(at.bound);
        set_variable(partial, cut.variable, child);
        explore(partial, &at);
        unset_variable(partial, cut.variable);
      }
      return;
    }
    std::vector<std::pair<NodeBound, CountInterval>> children;
    for (CountInterval child : cut.children) {
      set_variable(partial, cut.variable, child);
      children.emplace_back(bounder_.evaluate(partial, enough(), &at), child);
      unset_variable(partial, cut.variable);
    }
    std::stable_sort(children.begin(), children.end(), [](const auto& a, const auto& b) {
      return a.first.bound != b.first.bound ? a.first.bound < b.first.bound : a.second.lo > b.second.lo;
    });
    for (const auto& [child_bound, child] : children) {
      if (trivially_optimal()) return;
      if (budget_.exhausted) return left_open(at.bound);
      if (prune(child_bound.bound)) continue;
      if (!budget_.spend()) {
        left_open(child_bound.bound);
        continue;
      }
      set_variable(partial, cut.variable, child);
      explore_at(partial, child_bound);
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
  bool list_ties_;  // ties explored by this search (small problems) or listed afterwards (least_list.hpp)
  std::uint64_t open_bound_ = std::numeric_limits<std::uint64_t>::max();
};

}  // namespace

LowerBoundProof prove_lower_bound(const DenseCovering& dense, std::uint64_t threshold, Budget& budget,
                                  std::size_t tree_cap, std::size_t lp_from_counts) {
  return LowerBoundSearch(dense, threshold, budget, tree_cap, lp_from_counts).run();
}

Optimum minimize(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                 const calc::Measure& measure, Budget& budget, std::size_t alternative_cap,
                 std::size_t lp_from_counts) {
  DenseCovering dense(resources, problem, measure);
  return Minimizer(resources, dense, budget, alternative_cap, lp_from_counts).run();
}

Feasibility find_installation(const calc::ResourceTable& resources, const calc::CoveringProblem& problem,
                              const calc::ResourceCounts& extra, Budget& budget, std::size_t lp_from_counts) {
  calc::Measure m{extra, true};
  DenseCovering dense(resources, problem, m);
  Feasibility out;
  LowerBoundProof proof = prove_lower_bound(dense, 1, budget, default_tree_cap, lp_from_counts);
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
