#pragma once
/// The LP relaxation of a covering problem, solved by COIN-OR's CLP: its dual prices feed the price bound
/// (any prices give a true bound, so the kernel checks the bound without an LP solver), and its primal
/// counts guide the search's splits and roundings.
#include <memory>
#include <vector>

#include "calculus/covering.hpp"

class ClpSimplex;

namespace iinv::prover {

struct LpSolution {
  bool solved = false;
  calc::ResourceCounts prices;         // numerators over calc::price_scale, each within [0, weight]
  std::vector<std::vector<double>> x;  // group -> cover -> fractional count
};

/// One model per search: each solve changes only the count bounds and warm-starts from the last basis.
/// Deterministic: the same sequence of solves gives the same answers.
class LpRelaxation {
 public:
  explicit LpRelaxation(const calc::DenseCovering& dense);
  ~LpRelaxation();
  LpRelaxation(const LpRelaxation&) = delete;
  LpRelaxation& operator=(const LpRelaxation&) = delete;

  LpSolution solve(const calc::PartialAssignment& partial);

 private:
  const calc::DenseCovering& dense_;
  std::unique_ptr<ClpSimplex> model_;
  std::vector<int> first_column_;  // group -> its first cover's column
};

/// A complete assignment near the LP's counts that agrees with `partial`: each count rounded, then each
/// group's total put right by moving agents where the rounding was furthest off. A quick incumbent.
calc::Assignment round_to_assignment(const calc::CoveringProblem& problem, const calc::PartialAssignment& partial,
                                     const std::vector<std::vector<double>>& x);

}  // namespace iinv::prover
