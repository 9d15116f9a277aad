#include "prover/lp_relaxation.hpp"

#include <algorithm>
#include <cmath>

#include <ClpSimplex.hpp>

namespace iinv::prover {

// Columns: x[g][c], agents of group g on cover c, then z[t], the instances of type t bought beyond the
// free supply. Rows: each group's counts add up to its agents; each type's usage (both pools) minus z[t]
// stays within its free supply. Minimising sum weight[t] * z[t] relaxes the measure; the rows' duals are
// the prices whose price bound equals the LP optimum (Lagrangian duality).
LpRelaxation::LpRelaxation(const calc::DenseCovering& dense) : dense_(dense), model_(std::make_unique<ClpSimplex>()) {
  const calc::CoveringProblem& p = dense.problem();
  const auto groups = static_cast<int>(p.groups.size());
  const auto types = static_cast<int>(dense.types().size());
  int columns = 0;
  for (const calc::DemandGroup& g : p.groups) {
    first_column_.push_back(columns);
    columns += static_cast<int>(g.covers.size());
  }
  // Column-ordered (CSC) arrays, built in one pass.
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> rows;
  std::vector<double> values, lower, upper, cost;
  for (int g = 0; g < groups; ++g) {
    for (std::size_t c = 0; c < p.groups[g].covers.size(); ++c) {
      rows.push_back(g);
      values.push_back(1.0);
      for (const calc::DenseCovering::Entry& e : dense.cover_entries(g, c)) {
        rows.push_back(groups + static_cast<int>(e.type));
        values.push_back(static_cast<double>(e.count));
      }
      starts.push_back(static_cast<CoinBigIndex>(rows.size()));
      lower.push_back(0);
      upper.push_back(static_cast<double>(p.groups[g].count));
      cost.push_back(0);
    }
  }
  first_addition_column_ = columns;
  for (int t = 0; t < types; ++t) {
    rows.push_back(groups + t);
    values.push_back(-1.0);
    starts.push_back(static_cast<CoinBigIndex>(rows.size()));
    lower.push_back(0);
    upper.push_back(COIN_DBL_MAX);
    cost.push_back(static_cast<double>(dense.weight(t)));
  }
  std::vector<double> row_lower, row_upper;
  for (const calc::DemandGroup& g : p.groups) {
    row_lower.push_back(static_cast<double>(g.count));
    row_upper.push_back(static_cast<double>(g.count));
  }
  for (int t = 0; t < types; ++t) {
    row_lower.push_back(-COIN_DBL_MAX);
    row_upper.push_back(static_cast<double>(dense.free_supply(t)));
  }
  model_->setLogLevel(0);
  // Unscaled: the entries are small whole numbers (1, -1 and cover counts), and scaling them again at every
  // solve was a fifth of the R* listing's time on the bench's large reductions.
  model_->scaling(0);
  model_->loadProblem(columns + types, groups + types, starts.data(), rows.data(), values.data(), lower.data(),
                      upper.data(), cost.data(), row_lower.data(), row_upper.data());
}

LpRelaxation::~LpRelaxation() = default;

void LpRelaxation::bound_additions(std::size_t type, double lo, double hi) {
  model_->setColumnBounds(first_addition_column_ + static_cast<int>(type), lo, hi);
}

double LpRelaxation::objective() const { return model_->objectiveValue(); }

std::vector<unsigned char> LpRelaxation::basis() const {
  const unsigned char* status = model_->statusArray();
  if (!status) return {};
  return {status, status + model_->numberColumns() + model_->numberRows()};
}

void LpRelaxation::start_from(const std::vector<unsigned char>& basis) {
  if (basis.size() != static_cast<std::size_t>(model_->numberColumns() + model_->numberRows())) return;
  // Written in place once there is a status array: CLP keeps its work areas between solves (see solve).
  if (unsigned char* status = model_->statusArray()) {
    std::copy(basis.begin(), basis.end(), status);
  } else {
    model_->copyinStatus(basis.data());
  }
}

LpSolution LpRelaxation::solve(const calc::PartialAssignment& partial) {
  const calc::CoveringProblem& p = dense_.problem();
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const auto& decided = partial[g];
    for (std::size_t c = 0; c < p.groups[g].covers.size(); ++c) {
      const int column = first_column_[g] + static_cast<int>(c);
      if (c < decided.size()) {
        model_->setColumnBounds(column, static_cast<double>(decided[c].lo), static_cast<double>(decided[c].hi));
      } else {
        model_->setColumnBounds(column, 0, static_cast<double>(p.groups[g].count));
      }
    }
  }
  // 1: keep the work areas between solves, a search solves thousands of nearby LPs; 4: and keep the
  // matrix's checks and row copy, since only bounds change (CLP tracks that in its whatsChanged flags).
  model_->dual(0, 1 | 4);
  LpSolution out;
  if (!model_->isProvenOptimal()) {
    out.infeasible = model_->isProvenPrimalInfeasible();
    return out;
  }
  out.solved = true;
  const double* dual = model_->dualRowSolution();
  const double* primal = model_->primalColumnSolution();
  const auto groups = p.groups.size();
  for (std::size_t t = 0; t < dense_.types().size(); ++t) {
    // CLP's dual of a <= row in a minimisation is <= 0: raising the supply lowers the cost.
    const double price = -dual[groups + t] * static_cast<double>(calc::price_scale);
    const auto limit = static_cast<double>(dense_.price_limit(t));
    const auto numerator = static_cast<std::int64_t>(std::llround(std::clamp(price, 0.0, limit)));
    if (numerator > 0) out.prices[dense_.types()[t]] = static_cast<std::uint64_t>(numerator);
  }
  out.x.resize(groups);
  for (std::size_t g = 0; g < groups; ++g) {
    out.x[g].assign(primal + first_column_[g], primal + first_column_[g] + p.groups[g].covers.size());
  }
  return out;
}

}  // namespace iinv::prover

namespace iinv::prover {

bool optimum_within(const LpSolution& lp, const calc::PartialAssignment& partial) {
  constexpr double tolerance = 1e-9;
  for (std::size_t g = 0; g < partial.size(); ++g) {
    for (std::size_t c = 0; c < partial[g].size(); ++c) {
      const double v = lp.x[g][c];
      if (v < static_cast<double>(partial[g][c].lo) - tolerance ||
          v > static_cast<double>(partial[g][c].hi) + tolerance) {
        return false;
      }
    }
  }
  return true;
}

calc::Assignment round_to_assignment(const calc::CoveringProblem& problem, const calc::PartialAssignment& partial,
                                     const std::vector<std::vector<double>>& x) {
  calc::Assignment out(problem.groups.size());
  for (std::size_t g = 0; g < problem.groups.size(); ++g) {
    const std::size_t covers = problem.groups[g].covers.size();
    const std::uint64_t n = problem.groups[g].count;
    std::vector<calc::CountInterval> range(covers, calc::CountInterval{0, n});
    for (std::size_t c = 0; c < partial[g].size() && c < covers; ++c) range[c] = partial[g][c];
    out[g].assign(covers, 0);
    std::uint64_t sum = 0;
    for (std::size_t c = 0; c < covers; ++c) {
      const double v = std::clamp(x[g][c], static_cast<double>(range[c].lo), static_cast<double>(range[c].hi));
      out[g][c] = static_cast<std::uint64_t>(std::llround(v));
      sum += out[g][c];
    }
    // Moves one agent at a time; the LP's counts add up to n, so only a few move.
    auto shortfall = [&](std::size_t c) { return x[g][c] - static_cast<double>(out[g][c]); };
    while (sum != n && covers > 0) {
      std::size_t pick = covers;
      for (std::size_t c = 0; c < covers; ++c) {
        const bool can = sum < n ? out[g][c] < range[c].hi : out[g][c] > range[c].lo;
        if (!can) continue;
        if (pick == covers || (sum < n ? shortfall(c) > shortfall(pick) : shortfall(c) < shortfall(pick))) pick = c;
      }
      if (pick == covers) break;  // the intervals cannot add up (no completion): leave it to the caller
      if (sum < n) ++out[g][pick], ++sum;
      else --out[g][pick], --sum;
    }
  }
  return out;
}

}  // namespace iinv::prover
