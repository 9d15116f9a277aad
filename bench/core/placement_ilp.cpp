#include "placement_ilp.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include <CbcModel.hpp>
#include <CoinModel.hpp>
#include <OsiClpSolverInterface.hpp>

namespace iinv::bench {

// Variables: y[a][s] in {0,1}, agent a carries server s (shared servers of its shared demands); m[t][p] >= 0
// integer, instances of t missing in pool p. Rows: every shared demand of every agent served by some y;
// usage of t in pool p (exclusive units as constants, y's) minus m[t][p] at most B's instances; a cut per
// excluded R: sum over t of an indicator "m_t >= R_t"... written as: not all of R's resources at R's
// counts, through binaries w[R][t] <= m_t / R_t and sum_t w[R][t] <= |R| - 1 (R is then not contained).
// Minimise sum cost(t) * m[t][p].
CbcAnswer cbc_least_additions(const calc::ResourceTable& resources, const calc::CoveringProblem& problem, int seconds,
                              const std::vector<calc::ResourceCounts>& excluded) {
  CoinModel m;
  std::map<std::pair<calc::ResourceId, int>, std::map<int, double>> usage;  // (t, pool) -> column -> coefficient
  std::map<std::pair<calc::ResourceId, int>, double> constant;
  int columns = 0;
  auto column = [&](double lo, double hi, double cost, bool integer) {
    m.setColumnBounds(columns, lo, hi);
    m.setObjective(columns, cost);
    m.setColumnIsInteger(columns, integer);
    return columns++;
  };
  int rows = 0;
  for (const calc::DemandGroup& g : problem.groups) {
    for (std::uint64_t agent = 0; agent < g.count; ++agent) {
      std::map<calc::ResourceId, int> y;
      for (const auto& [d, n] : g.demand.units) {
        if (resources[d].exclusive) {
          constant[{d, g.pool}] += static_cast<double>(n);
          continue;
        }
        std::vector<int> serving;
        for (calc::ResourceId s : resources.servers_of(d)) {
          if (resources[s].exclusive || resources[s].kind == calc::Kind::mechanics) continue;
          auto [it, inserted] = y.emplace(s, 0);
          if (inserted) {
            it->second = column(0, 1, 0, true);
            usage[{s, g.pool}][it->second] += 1;
          }
          serving.push_back(it->second);
        }
        for (int c : serving) m.setElement(rows, c, 1.0);
        m.setRowBounds(rows++, 1, COIN_DBL_MAX);
      }
    }
  }
  std::map<calc::ResourceId, std::vector<int>> missing_of;
  std::set<std::pair<calc::ResourceId, int>> keys;
  for (const auto& [k, v] : usage) keys.insert(k);
  for (const auto& [k, v] : constant) keys.insert(k);
  for (const auto& key : keys) {
    const auto [t, pool] = key;
    const int miss = column(0, COIN_DBL_MAX, static_cast<double>(resources[t].cost), true);
    missing_of[t].push_back(miss);
    auto have_it = problem.available[pool].find(t);
    const double have = have_it == problem.available[pool].end() ? 0 : static_cast<double>(have_it->second);
    if (usage.count(key)) {
      for (const auto& [c, coef] : usage[key]) m.setElement(rows, c, coef);
    }
    m.setElement(rows, miss, -1.0);
    const double fixed = constant.count(key) ? constant[key] : 0;
    m.setRowBounds(rows++, -COIN_DBL_MAX, have - fixed);
  }
  for (const calc::ResourceCounts& r : excluded) {
    std::vector<int> w;
    for (const auto& [t, n] : r) {
      const int b = column(0, 1, 0, true);
      w.push_back(b);
      // n * w <= sum of m_t over pools
      m.setElement(rows, b, static_cast<double>(n));
      for (int c : missing_of[t]) m.setElement(rows, c, -1.0);
      m.setRowBounds(rows++, -COIN_DBL_MAX, 0);
    }
    // R itself (or more) is cut off: some resource below its count. Each w must be 1 when m_t >= n, forced by
    // a big-M on the other side: m_t <= n - 1 + M * w.
    for (std::size_t i = 0; i < w.size(); ++i) {
      auto it = r.begin() + static_cast<std::ptrdiff_t>(i);
      for (int c : missing_of[it->first]) m.setElement(rows, c, 1.0);
      m.setElement(rows, w[i], -1e6);
      m.setRowBounds(rows++, -COIN_DBL_MAX, static_cast<double>(it->second) - 1);
    }
    for (int b : w) m.setElement(rows, b, 1.0);
    m.setRowBounds(rows++, -COIN_DBL_MAX, static_cast<double>(w.size()) - 1);
  }
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadFromCoinModel(m);
  CbcModel model(solver);
  const std::string limit = std::to_string(seconds);
  const char* argv[] = {"core_bench", "-log", "0", "-sec", limit.c_str(), "-solve", "-quit"};
  const auto start = std::chrono::steady_clock::now();
  CbcMain0(model);
  CbcMain1(static_cast<int>(std::size(argv)), argv, model);
  CbcAnswer out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.finished = model.isProvenOptimal();
  out.infeasible = model.isProvenInfeasible();
  out.value = model.getObjValue();
  if (const double* x = model.bestSolution()) {
    for (const auto& [t, list] : missing_of) {
      double sum = 0;
      for (int c : list) sum += x[c];
      if (std::llround(sum) > 0) out.additions[t] = static_cast<std::uint64_t>(std::llround(sum));
    }
  }
  return out;
}

CbcAll cbc_every_least_addition(const calc::ResourceTable& resources, const calc::CoveringProblem& problem, int seconds,
                                std::size_t cap) {
  CbcAll out;
  std::vector<calc::ResourceCounts> found;
  out.finished = true;
  for (;;) {
    const CbcAnswer a = cbc_least_additions(resources, problem, seconds, found);
    out.seconds += a.seconds;
    if (!a.finished) {
      // Nothing is left once every addition is cut off; anything else is CBC's time limit.
      out.finished = a.infeasible && !found.empty();
      break;
    }
    if (found.empty()) out.value = a.value;
    else if (a.value > out.value + 0.5) break;
    found.push_back(a.additions);
    if (found.size() > cap) break;
  }
  out.least = std::move(found);
  return out;
}

}  // namespace iinv::bench
