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
  bool infeasible = false;             // proved to have no solution (not a numerical failure)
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
  /// Bounds on z[t], the instances of dense type t bought beyond the free supply (default [0, inf)): the
  /// relaxation of "the additions hold between lo and hi of t" that listing every least R* searches under.
  void bound_additions(std::size_t type, double lo, double hi);
  /// The LP optimum's value at the last solve.
  double objective() const;
  /// The last solve's basis (each column's and row's status), and a basis to start the next solve from.
  /// A basis that was optimal for some bounds stays dual feasible when bounds are only tightened, so the
  /// next solve is a pure dual simplex; the last solve's basis may not be (the listing loosens the caps it
  /// set), and CLP then falls back to its primal simplex.
  std::vector<unsigned char> basis() const;
  void start_from(const std::vector<unsigned char>& basis);

 private:
  const calc::DenseCovering& dense_;
  std::unique_ptr<ClpSimplex> model_;
  std::vector<int> first_column_;  // group -> its first cover's column
  int first_addition_column_ = 0;  // z[0]
};

/// True when every decided count's interval holds the LP's value for it: the LP optimum of a node is then
/// the optimum of this smaller box too (same value, same duals), with no solve.
bool optimum_within(const LpSolution& lp, const calc::PartialAssignment& partial);

/// A complete assignment near the LP's counts that agrees with `partial`: each count rounded, then each
/// group's total put right by moving agents where the rounding was furthest off. A quick incumbent.
calc::Assignment round_to_assignment(const calc::CoveringProblem& problem, const calc::PartialAssignment& partial,
                                     const std::vector<std::vector<double>>& x);

}  // namespace iinv::prover
