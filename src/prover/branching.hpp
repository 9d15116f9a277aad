#pragma once
/// How the search cuts the space of assignments: which count to decide next and into which ranges. The
/// kernel accepts any choice that follows the tree rules (a group's covers in order, children tiling the
/// range), so nothing here needs to be trusted.
#include <cstdint>
#include <vector>

#include "calculus/covering.hpp"

namespace iinv::prover {

/// A count to decide: refine a group's open interval, or decide the group's next cover.
struct Variable {
  std::size_t group = 0;
  std::size_t cover = 0;
  calc::CountInterval range;
  bool refine = false;
};

/// The count a group must decide next, if any: its open interval, else its next cover but the last.
bool group_variable(const calc::CoveringProblem& p, const calc::PartialAssignment& partial, std::size_t g, Variable& v);
/// Counting order: the first group's open interval, else the next cover of the first group with a choice.
bool next_variable(const calc::CoveringProblem& p, const calc::PartialAssignment& partial, Variable& v);
calc::Assignment complete_assignment(const calc::CoveringProblem& p, const calc::PartialAssignment& partial);
void set_variable(calc::PartialAssignment& partial, const Variable& v, calc::CountInterval value);
void unset_variable(calc::PartialAssignment& partial, const Variable& v);

/// A cut of a count's range into children in increasing order, and the child to try first.
struct Cut {
  Variable variable;
  std::vector<calc::CountInterval> children;
  std::size_t preferred = 0;
};

/// Counting mode: next_variable's count, cut at the count the counting bound likes best (see branching.cpp).
bool counting_cut(const calc::DenseCovering& dense, calc::PartialAssignment& partial, Cut& cut);
/// LP mode: the count whose LP value is furthest from whole, cut at that value. Returns false when every
/// count is fixed.
bool lp_cut(const calc::CoveringProblem& p, const calc::PartialAssignment& partial,
            const std::vector<std::vector<double>>& x, Cut& cut);

}  // namespace iinv::prover
