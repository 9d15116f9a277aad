#include "design/team_lp.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <ClpSimplex.hpp>

namespace iinv::design {

// Columns: x[g][c] (agents of group g on cover c), a[t][pool] (instances of t added to a pool, at its
// weight), n[r] (bodies of robot type r, at its cost). Rows: each group's counts add up; for each resource
// and pool, usage - supply of the bodies - additions <= 0; the body total within its bounds.
TeamLp::TeamLp(const TeamProblem& p) : p_(p), model_(std::make_unique<ClpSimplex>()) {
  std::map<calc::ResourceId, int> index;
  auto type_of = [&](calc::ResourceId id) {
    auto [it, inserted] = index.emplace(id, static_cast<int>(types_.size()));
    if (inserted) types_.push_back(id);
    return it->second;
  };
  for (const calc::DemandGroup& g : p.base.groups) {
    for (const calc::Cover& c : g.covers) {
      for (const auto& [id, n] : c) type_of(id);
    }
  }
  const auto groups = static_cast<int>(p.base.groups.size());
  auto resource_row = [&](int t, int pool) { return groups + 2 * t + pool; };
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> rows;
  std::vector<double> values, lower, upper, cost;
  auto end_column = [&](double lo, double hi, double c) {
    starts.push_back(static_cast<CoinBigIndex>(rows.size()));
    lower.push_back(lo);
    upper.push_back(hi);
    cost.push_back(c);
  };
  for (int g = 0; g < groups; ++g) {
    const calc::DemandGroup& group = p.base.groups[static_cast<std::size_t>(g)];
    for (const calc::Cover& c : group.covers) {
      rows.push_back(g);
      values.push_back(1.0);
      for (const auto& [id, n] : c) {
        rows.push_back(resource_row(index.at(id), group.pool));
        values.push_back(static_cast<double>(n));
      }
      end_column(0, static_cast<double>(group.count), 0);
    }
  }
  const auto types = static_cast<int>(types_.size());
  for (int t = 0; t < types; ++t) {
    for (int pool = 0; pool < 2; ++pool) {
      rows.push_back(resource_row(t, pool));
      values.push_back(-1.0);
      end_column(0, COIN_DBL_MAX, static_cast<double>(p.weighted[types_[static_cast<std::size_t>(t)]].cost));
    }
  }
  body_row_ = groups + 2 * types;
  first_body_column_ = static_cast<int>(starts.size()) - 1;
  for (const RobotType& r : p.types) {
    for (const auto& [id, n] : r.supply) {
      auto it = index.find(id);
      if (it == index.end()) continue;  // nothing of A's demand uses it
      rows.push_back(resource_row(it->second, calc::on_body));
      values.push_back(-static_cast<double>(n));
    }
    rows.push_back(body_row_);
    values.push_back(1.0);
    end_column(0, static_cast<double>(r.limit), static_cast<double>(r.cost));
  }
  std::vector<double> row_lower, row_upper;
  for (const calc::DemandGroup& g : p.base.groups) {
    row_lower.push_back(static_cast<double>(g.count));
    row_upper.push_back(static_cast<double>(g.count));
  }
  for (int i = 0; i < 2 * types; ++i) {
    row_lower.push_back(-COIN_DBL_MAX);
    row_upper.push_back(0);
  }
  row_lower.push_back(static_cast<double>(p.min_bodies));
  row_upper.push_back(static_cast<double>(p.max_bodies));
  model_->setLogLevel(0);
  model_->loadProblem(static_cast<int>(starts.size()) - 1, body_row_ + 1, starts.data(), rows.data(), values.data(),
                      lower.data(), upper.data(), cost.data(), row_lower.data(), row_upper.data());
  // Each solve sizes CLP's arrays afresh; with persistence they are reallocated only when a solve needs
  // larger ones. Only memory changes, not the pivots: every solution is the one CLP gave without it.
  // (Set after loading: CLP copies the loaded matrix into its permanent arrays.)
  model_->setPersistenceFlag(1);
  // Unscaled: CLP scaled the whole matrix again at every solve (a tenth of a tie search's time on labs with
  // many covers per demand, whose matrices are the largest), and its entries are small whole counts.
  model_->scaling(0);
}

TeamLp::~TeamLp() = default;

TeamLpSolution TeamLp::solve(const TeamRegion& region, std::uint64_t min_bodies, std::uint64_t max_bodies) {
  for (std::size_t r = 0; r < region.size(); ++r) {
    model_->setColumnBounds(first_body_column_ + static_cast<int>(r), static_cast<double>(region[r].lo),
                            static_cast<double>(region[r].hi));
  }
  model_->setRowBounds(body_row_, static_cast<double>(min_bodies), static_cast<double>(max_bodies));
  // Only bounds change between solves, so CLP keeps its work areas (option 1): building and freeing them
  // on every solve was a large part of a search's time. It also skips what it can of their set-up (option
  // 4, by CLP's record of what changed: only bounds): with the model unscaled (see the constructor), 10-15%
  // off the whole query on substitutes 20 x 400 labs, whose matrices are the largest; with scaling on it
  // had changed nothing measurable (docs/design.md, "Measured"). Only speed rides on this: the prices are checked
  // exactly, and a solve that fails gives no prices, which bound nothing but are still true. (Keeping the factorization
  // too, option 2, trips an assertion of CLP's dual after bound changes.)
  model_->dual(0, 5);
  TeamLpSolution out;
  if (!model_->isProvenOptimal()) return out;
  out.solved = true;
  const double* dual = model_->dualRowSolution();
  const double* primal = model_->primalColumnSolution();
  const auto groups = p_.base.groups.size();
  for (std::size_t t = 0; t < types_.size(); ++t) {
    const auto limit = static_cast<double>(p_.weighted[types_[t]].cost) * static_cast<double>(calc::price_scale);
    for (int pool = 0; pool < 2; ++pool) {
      // The dual of a <= row in a minimisation is <= 0: more supply, less cost.
      const double price =
          -dual[groups + 2 * t + static_cast<std::size_t>(pool)] * static_cast<double>(calc::price_scale);
      const auto numerator = static_cast<std::int64_t>(std::floor(std::clamp(price, 0.0, limit)));
      if (numerator > 0) out.prices[static_cast<std::size_t>(pool)][types_[t]] = static_cast<std::uint64_t>(numerator);
    }
  }
  for (std::size_t r = 0; r < p_.types.size(); ++r)
    out.bodies.push_back(primal[first_body_column_ + static_cast<int>(r)]);
  const double* column = primal;  // the cover columns come first, group by group
  for (const calc::DemandGroup& g : p_.base.groups) {
    out.covers.emplace_back(column, column + g.covers.size());
    column += g.covers.size();
  }
  return out;
}

}  // namespace iinv::design
