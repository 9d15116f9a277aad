#include "baselines.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <CbcModel.hpp>
#include <OsiClpSolverInterface.hpp>

#include "design/team_search.hpp"

namespace iinv::bench {

std::vector<Point> pareto(std::vector<Point> all) {
  std::vector<Point> front;
  for (const Point& a : all) {
    bool beaten = false;
    for (const Point& b : all) {
      const bool weakly =
          std::get<0>(b) <= std::get<0>(a) && std::get<1>(b) <= std::get<1>(a) && std::get<2>(b) <= std::get<2>(a);
      if (weakly && b != a) beaten = true;
    }
    if (!beaten && std::find(front.begin(), front.end(), a) == front.end()) front.push_back(a);
  }
  std::sort(front.begin(), front.end());
  return front;
}

BruteForce brute_force_front(const design::TeamProblem& p, std::uint64_t nodes) {
  std::vector<Point> all;
  design::Team t(p.types.size(), 0);
  prover::Budget budget{nodes};
  BruteForce out;
  out.finished = true;
  std::function<void(std::size_t, std::uint64_t)> visit = [&](std::size_t r, std::uint64_t bodies) {
    if (!out.finished) return;
    if (r == t.size()) {
      if (bodies < p.min_bodies) return;
      const design::TeamEvaluation e = design::evaluate_team(p, t, budget);
      if (!e.complete) out.finished = false;
      if (e.cost < p.no_team_cost) all.emplace_back(e.cost, p.task_bits, bodies);
      return;
    }
    for (std::uint64_t n = 0; n <= p.types[r].limit && bodies + n <= p.max_bodies; ++n) {
      t[r] = n;
      visit(r + 1, bodies + n);
    }
    t[r] = 0;
  };
  visit(0, 0);
  out.front = pareto(std::move(all));
  return out;
}

std::string team_lp_file(const design::TeamProblem& p, std::uint64_t max_bodies) {
  std::ostringstream objective, rows, bounds, integers;
  objective << "Minimize\n obj:";
  std::map<std::pair<calc::ResourceId, int>, std::vector<std::string>> usage;
  for (std::size_t g = 0; g < p.base.groups.size(); ++g) {
    const calc::DemandGroup& group = p.base.groups[g];
    rows << " g" << g << ":";
    for (std::size_t c = 0; c < group.covers.size(); ++c) {
      rows << (c ? " + " : " ") << "x_" << g << "_" << c;
      integers << " x_" << g << "_" << c;
      for (const auto& [id, n] : group.covers[c]) usage[{id, group.pool}].push_back(fmt::format("{} x_{}_{}", n, g, c));
    }
    rows << " = " << group.count << "\n";
  }
  for (std::size_t r = 0; r < p.types.size(); ++r) {
    objective << " + " << p.types[r].cost << " n_" << r;
    bounds << " 0 <= n_" << r << " <= " << p.types[r].limit << "\n";
    integers << " n_" << r;
  }
  for (const auto& [key, terms] : usage) {
    const auto [id, pool] = key;
    objective << " + " << p.weighted[id].cost << " a_" << id << "_" << pool;
    integers << " a_" << id << "_" << pool;
    rows << " u_" << id << "_" << pool << ":";
    for (std::size_t i = 0; i < terms.size(); ++i) rows << (i ? " + " : " ") << terms[i];
    if (pool == calc::on_body) {
      for (std::size_t r = 0; r < p.types.size(); ++r) {
        auto it = p.types[r].supply.find(id);
        if (it != p.types[r].supply.end()) rows << " - " << it->second << " n_" << r;
      }
    }
    rows << " - a_" << id << "_" << pool << " <= 0\n";
  }
  rows << " bodies:";
  for (std::size_t r = 0; r < p.types.size(); ++r) rows << (r ? " + " : " ") << "n_" << r;
  rows << " >= " << p.min_bodies << "\n bodies_max:";
  for (std::size_t r = 0; r < p.types.size(); ++r) rows << (r ? " + " : " ") << "n_" << r;
  rows << " <= " << max_bodies << "\n";
  return objective.str() + "\nSubject To\n" + rows.str() + "Bounds\n" + bounds.str() + "General\n" + integers.str() +
         "\nEnd\n";
}

CbcResult cbc_least(const design::TeamProblem& p, std::uint64_t max_bodies, const std::filesystem::path& dir,
                    double seconds) {
  const auto file = dir / "team.lp";
  std::ofstream(file) << team_lp_file(p, max_bodies);
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  CbcResult out;
  if (solver.readLp(file.c_str()) != 0) return out;
  CbcModel model(solver);
  const std::string limit = fmt::format("{}", seconds);
  const char* argv[] = {"design_bench", "-log", "0", "-sec", limit.c_str(), "-solve", "-quit"};
  using Clock = ThreadClock;
  const auto start = Clock::now();
  CbcMain0(model);
  CbcMain1(static_cast<int>(std::size(argv)), argv, model);
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  out.finished = model.isProvenOptimal() || model.isProvenInfeasible();
  out.feasible = model.isProvenOptimal() && model.bestSolution() != nullptr;
  if (!out.feasible) return out;
  out.cost = static_cast<std::uint64_t>(std::llround(model.getObjValue()));
  const double* x = model.bestSolution();
  const OsiSolverInterface* s = model.solver();
  for (int i = 0; i < s->getNumCols(); ++i) {
    if (s->getColName(i).rfind("n_", 0) == 0) out.bodies += static_cast<std::uint64_t>(std::llround(x[i]));
  }
  return out;
}

CbcFront cbc_front(const design::TeamProblem& p, const std::filesystem::path& dir, double seconds) {
  CbcFront out;
  std::vector<Point> all;
  std::uint64_t bound = p.max_bodies;
  out.finished = true;
  while (bound >= p.min_bodies) {
    if (out.seconds >= seconds) {  // the whole chain shares the time limit
      out.finished = false;
      break;
    }
    const CbcResult r = cbc_least(p, bound, dir, seconds - out.seconds);
    out.seconds += r.seconds;
    if (!r.finished) {
      out.finished = false;
      break;
    }
    // Costs at or above no_team_cost buy a resource the catalogue does not offer: no team serves.
    if (!r.feasible || r.cost >= p.no_team_cost) break;
    all.emplace_back(r.cost, p.task_bits, r.bodies);
    if (r.bodies <= p.min_bodies) break;
    bound = r.bodies - 1;
  }
  out.front = pareto(std::move(all));
  return out;
}

}  // namespace iinv::bench
