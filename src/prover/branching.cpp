#include "prover/branching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iinv::prover {

using calc::CountInterval;
using calc::PartialAssignment;

bool group_variable(const calc::CoveringProblem& p, const PartialAssignment& partial, std::size_t g, Variable& v) {
  const auto& d = partial[g];
  if (!d.empty() && d.back().lo != d.back().hi) {
    v = {g, d.size() - 1, d.back(), true};
    return true;
  }
  if (d.size() + 1 >= p.groups[g].covers.size()) return false;
  std::uint64_t used = 0;
  for (const CountInterval& c : d) used += c.lo;
  const std::uint64_t rest = p.groups[g].count >= used ? p.groups[g].count - used : 0;
  v = {g, d.size(), {0, rest}, false};
  return true;
}

bool next_variable(const calc::CoveringProblem& p, const PartialAssignment& partial, Variable& v) {
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const auto& d = partial[g];
    if (!d.empty() && d.back().lo != d.back().hi) return group_variable(p, partial, g, v);
  }
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    if (group_variable(p, partial, g, v)) return true;
  }
  return false;
}

calc::Assignment complete_assignment(const calc::CoveringProblem& p, const PartialAssignment& partial) {
  calc::Assignment x(p.groups.size());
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

std::vector<CountInterval> exploration_order(const Cut& cut) {
  std::vector<CountInterval> order = cut.children;
  const auto p = static_cast<std::ptrdiff_t>(cut.preferred);
  std::rotate(order.begin(), order.begin() + p, order.begin() + p + 1);
  return order;
}

// A few values: each alone. A count decided for the first time: the count the counting bound likes best
// among the range's ends and its breakpoints (where a type the cover uses runs out of room; the bound is
// linear in the count between them), alone, and the counts below and above it, which the bound usually
// prunes at once; so an 11,000-element array takes as many nodes as one element. A range that survives
// such a cut is halved, so no range is ever walked one count at a time.
bool counting_cut(const calc::DenseCovering& dense, PartialAssignment& partial, Cut& cut) {
  if (!next_variable(dense.problem(), partial, cut.variable)) return false;
  const Variable& v = cut.variable;
  const CountInterval r = v.range;
  cut.preferred = 0;
  cut.children.clear();
  if (r.hi - r.lo < 8) {
    for (std::uint64_t x = r.lo; x <= r.hi; ++x) cut.children.push_back({x, x});
    return true;
  }
  if (v.refine) {
    const std::uint64_t mid = r.lo + (r.hi - r.lo) / 2;
    cut.children = {{r.lo, mid}, {mid + 1, r.hi}};
    return true;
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
  if (best > r.lo) cut.children.push_back({r.lo, best - 1});
  cut.preferred = cut.children.size();
  cut.children.push_back({best, best});
  if (best < r.hi) cut.children.push_back({best + 1, r.hi});
  return true;
}

namespace {
constexpr double whole_tolerance = 1e-6;  // LP counts this close to a whole number count as whole

double clamped(const std::vector<std::vector<double>>& x, const Variable& v) {
  return std::clamp(x[v.group][v.cover], static_cast<double>(v.range.lo), static_cast<double>(v.range.hi));
}

double distance_from_whole(double value) { return std::abs(value - std::round(value)); }
}  // namespace

// Standard LP branching: a fractional count v is cut into [lo, floor v] and [floor v + 1, hi], the LP
// optimum is infeasible in both, and the side nearer v goes first. When every count a group may decide
// now is whole in the LP, a group that is fractional further on decides its count at the LP's value
// first (alone, with the ranges below and above it as the other cases).
bool lp_cut(const calc::CoveringProblem& p, const PartialAssignment& partial, const std::vector<std::vector<double>>& x,
            Cut& cut) {
  bool any = false, found_fractional_later = false;
  double most = whole_tolerance;
  Variable fractional, first, later;
  bool have_fractional = false;
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    Variable v;
    if (!group_variable(p, partial, g, v)) continue;
    if (!any) first = v, any = true;
    const double d = distance_from_whole(clamped(x, v));
    if (d > most) most = d, fractional = v, have_fractional = true;
    if (!found_fractional_later) {
      for (std::size_t c = v.cover + 1; c < x[g].size(); ++c) {
        if (distance_from_whole(x[g][c]) > whole_tolerance) {
          later = v;
          found_fractional_later = true;
          break;
        }
      }
    }
  }
  if (!any) return false;
  cut.children.clear();
  if (have_fractional) {
    cut.variable = fractional;
    const double value = clamped(x, fractional);
    const auto below = static_cast<std::uint64_t>(std::floor(value));
    cut.children = {{fractional.range.lo, below}, {below + 1, fractional.range.hi}};
    cut.preferred = value - std::floor(value) < 0.5 ? 0 : 1;
    return true;
  }
  cut.variable = found_fractional_later ? later : first;
  const CountInterval r = cut.variable.range;
  const auto at = static_cast<std::uint64_t>(std::llround(clamped(x, cut.variable)));
  if (at > r.lo) cut.children.push_back({r.lo, at - 1});
  cut.preferred = cut.children.size();
  cut.children.push_back({at, at});
  if (at < r.hi) cut.children.push_back({at + 1, r.hi});
  return true;
}

}  // namespace iinv::prover
