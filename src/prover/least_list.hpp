#pragma once
/// Every least addition R* of a large problem, once its least cost is known: the space of additions is
/// cut by which resource falls short of each R found (R* lists are search results the kernel is not
/// asked to check; minimality and refutations are proved by trees, search.hpp).
#include <cstdint>
#include <vector>

#include "calculus/covering.hpp"
#include "prover/search.hpp"

namespace iinv::prover {

struct LeastList {
  std::vector<calc::ResourceCounts> additions;  // each distinct, of cost `least`, not yet filtered for minimality
  bool capped = false;                          // more than `cap` were found; the list stops there
  bool complete = true;                         // false: the budget ran out (or the LP failed) before the end
};

class LpRelaxation;

/// `dense` measures by cost with nothing extra; `least` is its least value and `first` the additions of an
/// assignment that attains it. Lists `first` and every other addition of cost `least` that no listed one
/// is contained in, up to `cap` + 1 of them. `lp`, when given, is the least-cost search's relaxation of
/// `dense`, taken over (its bounds are changed) rather than built again: building one costs as much as
/// several solves on a large problem. `root_basis`, when not empty, is an optimal basis of its LP with no
/// count decided (LpRelaxation::basis): each search starts from a basis that is dual feasible for it.
LeastList list_least_additions(const calc::ResourceTable& resources, const calc::DenseCovering& dense,
                               std::uint64_t least, const calc::ResourceCounts& first, Budget& budget, std::size_t cap,
                               LpRelaxation* lp = nullptr, const std::vector<unsigned char>& root_basis = {});

}  // namespace iinv::prover
