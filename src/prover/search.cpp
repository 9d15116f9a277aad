#include "prover/search.hpp"

#include <algorithm>
#include <limits>
#include <set>

namespace iinv::prover {

using calc::Assignment;
using calc::BoundNode;
using calc::CountInterval;
using calc::DenseCovering;
using calc::PartialAssignment;

namespace {

// The next count to decide: refine a group's open interval first, else the next cover of the first
// group that still has a choice. Returns false when every count is fixed.
struct Variable {
  std::size_t group = 0;
  std::size_t cover = 0;
  CountInterval range;
  bool refine = false;
};

bool next_variable(const calc::CoveringProblem& p, const PartialAssignment& partial, Variable& v) {
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const auto& d = partial[g];
    if (!d.empty() && d.back().lo != d.back().hi) {
      v = {g, d.size() - 1, d.back(), true};
      return true;
    }
  }
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const auto& d = partial[g];
    if (d.size() + 1 < p.groups[g].covers.size()) {
      std::uint64_t used = 0;
      for (const CountInterval& c : d) used += c.lo;
      const std::uint64_t rest = p.groups[g].count >= used ? p.groups[g].count - used : 0;
      v = {g, d.size(), {0, rest}, false};
      return true;
    }
  }
  return false;
}

Assignment complete_assignment(const calc::CoveringProblem& p, const PartialAssignment& partial) {
  Assignment x(p.groups.size());
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    x[g].assign(p.groups[g].covers.size(), 0);
    std::uint64_t used = 0;
    for (std::size_t c = 0; c < partial[g].size(); ++c) {
      x[g][c] = partial[g][c].lo;
      used += partial[g][c].lo;
    }
    if (!x[g].empty()) x[g].back() = p.groups[g].count - used;
  }
  return x;
}

void set_variable(PartialAssignment& partial, const Variable& v, CountInterval value) {
  if (v.refine) partial[v.group][v.cover] = value;
  else partial[v.group].push_back(value);
}

void unset_variable(PartialAssignment& partial, const Variable& v) {
  if (v.refine) partial[v.group][v.cover] = v.range;
  else partial[v.group].pop_back();
}

// Cuts a count's range into children, in increasing order (the order the kernel checks them in). A few
// values: each alone. A count decided for the first time: the count the counting bound likes best among
// the range's ends and its breakpoints (where a type the cover uses runs out of room; the bound is linear
// in the count between them), alone, and the counts below and above it, which the bound usually prunes at
// once; so an 11,000-element array takes as many nodes as one element. A range that survives such a cut
// is halved, so no range is ever walked one count at a time. `preferred` is the child to try first.
std::vector<CountInterval> split(const DenseCovering& dense, PartialAssignment& partial, const Variable& v,
                                 std::size_t& preferred) {
  const CountInterval r = v.range;
  preferred = 0;
  std::vector<CountInterval> out;
  if (r.hi - r.lo < 8) {
    for (std::uint64_t x = r.lo; x <= r.hi; ++x) out.push_back({x, x});
    return out;
  }
  if (v.refine) {
    const std::uint64_t mid = r.lo + (r.hi - r.lo) / 2;
    return {{r.lo, mid}, {mid + 1, r.hi}};
  }
  std::vector<std::uint64_t> candidates = dense.breakpoints(partial, v.group, v.cover, r);
  candidates.push_back(r.lo);
  candidates.push_back(r.hi);
  std::uint64_t best = r.hi, best_bound = std::numeric_limits<std::uint64_t>::max();
  for (std::uint64_t x : candidates) {
    set_variable(partial, v, {x, x});
    const std::uint64_t bound = dense.lower_bound(partial);
    unset_variable(partial, v);
    if (bound < best_bound || (bound == best_bound && x > best)) {
      best_bound = bound;
      best = x;
    }
  }
  if (best > r.lo) out.push_back({r.lo, best - 1});
  preferred = out.size();
  out.push_back({best, best});
  if (best < r.hi) out.push_back({best + 1, r.hi});
  return out;
}

class LowerBoundSearch {
 public:
  LowerBoundSearch(const DenseCovering& dense, std::uint64_t threshold, Budget& budget, std::size_t cap)
      : dense_(dense), threshold_(threshold), budget_(budget), cap_(cap) {}

  LowerBoundProof run() {
    PartialAssignment partial(dense_.problem().groups.size());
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
    node.bound = dense_.lower_bound(partial);
    if (node.bound >= threshold_) return node;
    Variable v;
    if (!next_variable(dense_.problem(), partial, v)) {
      found_ = true;
      counterexample_ = complete_assignment(dense_.problem(), partial);
      return node;
    }
    node.leaf = false;
    node.group = v.group;
    node.cover = v.cover;
    // The preferred child first (an installation is found sooner), stored back in increasing order.
    std::size_t preferred = 0;
    std::vector<CountInterval> cut = split(dense_, partial, v, preferred);
    std::rotate(cut.begin(), cut.begin() + static_cast<std::ptrdiff_t>(preferred), cut.begin() + static_cast<std::ptrdiff_t>(preferred) + 1);
    for (CountInterval child : cut) {
      set_variable(partial, v, child);
      node.children.push_back(calc::BoundChild{child, explore(partial)});
      unset_variable(partial, v);
      if (found_ || stopped_) break;
    }
    std::sort(node.children.begin(), node.children.end(),
              [](const calc::BoundChild& a, const calc::BoundChild& b) { return a.range.lo < b.range.lo; });
    return node;
  }

  const DenseCovering& dense_;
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
      : resources_(resources), dense_(dense), budget_(budget), cap_(cap) {}

  Optimum run() {
    Optimum out;
    best_witness_ = greedy(dense_);
    best_ = dense_.value(best_witness_);
    record(best_witness_, best_);
    PartialAssignment partial(dense_.problem().groups.size());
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
    return calc::without_mechanics(resources_, calc::additions_needed(dense_.problem(), x));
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
    const std::uint64_t bound = dense_.lower_bound(partial);
    if (prune(bound)) return;
    Variable v;
    if (!next_variable(dense_.problem(), partial, v)) {
      record(complete_assignment(dense_.problem(), partial), bound);
      return;
    }
    // Most promising child first: lower bound, ties by larger counts (fills earlier covers).
    std::vector<std::pair<std::uint64_t, CountInterval>> children;
    std::size_t preferred = 0;
    for (CountInterval child : split(dense_, partial, v, preferred)) {
      set_variable(partial, v, child);
      children.emplace_back(dense_.lower_bound(partial), child);
      unset_variable(partial, v);
    }
    std::stable_sort(children.begin(), children.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second.lo > b.second.lo;
    });
    for (const auto& [child_bound, child] : children) {
      if (prune(child_bound) || budget_.exhausted) continue;
      set_variable(partial, v, child);
      explore(partial);
      unset_variable(partial, v);
    }
  }

  const calc::ResourceTable& resources_;
  const DenseCovering& dense_;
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
