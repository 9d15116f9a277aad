// Exact least additions on generated covering instances with `provides` chains: against brute force over
// every agent's covers (up to 8 agents; target 100x faster), and against CBC on an integer program of the
// same problem (tens to hundreds of agents; target: faster on every instance). The answers must agree
// every time: a difference aborts the run.
//
// Where the baselines come from. The brute force is tests/prover/brute_force.hpp run with
// skip_symmetric=false: the obvious correct method, every agent tried on every one of its minimal covers
// (prod |covers|^count assignments), no grouping, no symmetry breaking, no bound; it is not weakened here,
// the instances are made hard instead (chains 4 levels deep, 5 or 6 covers per demand, groups of up to 4
// identical agents). The integer program is the textbook encoding written by lp_of below, solved by
// Debian's CBC 2.10 (coinor-libcbc-dev) in this process, through the same entry point as the `cbc`
// command (CbcMain1: presolve, cuts, heuristics) with `-sec` as its time limit. Its time counts the solve
// alone: the LP file is written and read before the clock starts, so no process start-up or parsing is
// charged to CBC.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#if IINV_HAVE_CBC
#include <CbcModel.hpp>
#include <OsiClpSolverInterface.hpp>
#endif

#include "covering_support.hpp"
#include "instances.hpp"
#include "prover/brute_force.hpp"
#include "prover/search.hpp"

namespace iinv::bench {
namespace {

// range(0) agents; six instances per size over 16 shared kinds in chains 4 deep, in groups of 1 to 4
// identical agents, 5 or 6 minimal covers per demand. Both sides list every least addition.
void least_vs_brute_force(benchmark::State& state) {
  const auto agents = static_cast<std::size_t>(state.range(0));
  InstanceShape shape;
  shape.agents = agents;
  shape.kinds = 16;
  shape.levels = 4;
  shape.group_size = 4;
  shape.mixed_groups = true;
  shape.min_covers = 5;
  shape.max_covers = 6;
  std::vector<CoveringInstance> instances;
  for (std::uint64_t seed = 0; seed < 6; ++seed)
    instances.push_back(covering_instance(seed * 104729 + agents + 16, shape));
  double prover_seconds = 0, brute_seconds = 0;
  std::uint64_t tried = 0;
  for (auto _ : state) {
    for (const CoveringInstance& in : instances) {
      auto start = Clock::now();
      const prover::Optimum o = least_of(in);
      prover_seconds += since(start);
      start = Clock::now();
      const testing::BruteResult b = testing::brute_least(in.resources, in.problem, /*skip_symmetric=*/false);
      brute_seconds += since(start);
      tried += b.assignments_tried;
      if (!o.complete) disagree("the prover ran out of budget");
      if (o.value != b.least_cost) disagree(fmt::format("least cost {} vs brute force {}", o.value, b.least_cost));
      const std::set<calc::ResourceCounts> found(o.least_additions.begin(), o.least_additions.end());
      if (!o.alternatives_capped && found != b.least_additions) disagree("the least additions differ");
    }
  }
  state.counters["speedup_vs_brute_force"] = brute_seconds / prover_seconds;
  state.counters["brute_assignments"] = static_cast<double>(tried) / static_cast<double>(state.iterations());
}
BENCHMARK(least_vs_brute_force)->DenseRange(2, 8, 2)->Unit(benchmark::kMillisecond);

#if IINV_HAVE_CBC
// The same problem as an integer program: x[g][c] agents of group g on cover c (they add up to the
// group's count), m[t][p] instances of type t missing in pool p (at least usage minus B's), minimise
// sum of cost * m.
std::string lp_of(const CoveringInstance& in) {
  std::map<std::pair<calc::ResourceId, int>, std::vector<std::string>> usage;
  std::ostringstream constraints;
  for (std::size_t g = 0; g < in.problem.groups.size(); ++g) {
    const calc::DemandGroup& group = in.problem.groups[g];
    constraints << " g" << g << ":";
    for (std::size_t c = 0; c < group.covers.size(); ++c) {
      constraints << (c ? " + " : " ") << "x_" << g << "_" << c;
      for (const auto& [id, n] : group.covers[c]) usage[{id, group.pool}].push_back(fmt::format("{} x_{}_{}", n, g, c));
    }
    constraints << " = " << group.count << "\n";
  }
  std::ostringstream objective, integers;
  objective << "Minimize\n obj:";
  bool first = true;
  for (const auto& [key, terms] : usage) {
    const auto [id, pool] = key;
    const std::string m = fmt::format("m_{}_{}", id, pool);
    objective << (first ? " " : " + ") << in.resources[id].cost << " " << m;
    first = false;
    auto it = in.problem.available[pool].find(id);
    const std::uint64_t have = it == in.problem.available[pool].end() ? 0 : it->second;
    constraints << " u_" << id << "_" << pool << ":";
    for (std::size_t i = 0; i < terms.size(); ++i) constraints << (i ? " + " : " ") << terms[i];
    constraints << " - " << m << " <= " << have << "\n";
    integers << " " << m;
  }
  for (std::size_t g = 0; g < in.problem.groups.size(); ++g) {
    for (std::size_t c = 0; c < in.problem.groups[g].covers.size(); ++c) integers << " x_" << g << "_" << c;
  }
  if (first) objective << " 0 dummy";
  return objective.str() + "\nSubject To\n" + constraints.str() + "General\n" + integers.str() + "\nEnd\n";
}

// CBC's optimum within `seconds`; `finished` is false when it stopped on its time limit (or proved no
// optimum), and then the value means nothing. `seconds_taken` is CbcMain0 and CbcMain1 alone.
struct CbcResult {
  bool finished = false;
  double value = -1;
  double seconds_taken = 0;
};
CbcResult cbc_optimum(const CoveringInstance& in, const std::filesystem::path& dir, int seconds) {
  const auto lp = dir / "instance.lp";
  std::ofstream(lp) << lp_of(in);
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  if (solver.readLp(lp.c_str()) != 0) return {};
  CbcModel model(solver);
  const std::string limit = std::to_string(seconds);
  const char* argv[] = {"core_bench", "-log", "0", "-sec", limit.c_str(), "-solve", "-quit"};
  const auto start = Clock::now();
  CbcMain0(model);
  CbcMain1(static_cast<int>(std::size(argv)), argv, model);
  CbcResult out;
  out.seconds_taken = since(start);
  out.finished = model.isProvenOptimal();
  out.value = model.getObjValue();
  return out;
}

// range(0) agents, range(1) shared kinds in chains 3 deep; three instances each, groups of 5 identical agents,
// at most 40 covers per demand. Both sides compute the least cost (one least addition: CBC lists no
// alternatives, so ours lists one too). CBC gets cbc_seconds per instance, we get prover_nodes search nodes;
// a side that stops is reported (counters cbc_timeouts, prover_unfinished), and we count as faster on an
// instance only when we finished and proved the optimum. Per instance a line goes to stderr.
constexpr int cbc_seconds = 5;
constexpr std::uint64_t prover_nodes = 5000;
void least_vs_cbc(benchmark::State& state) {
  const auto agents = static_cast<std::size_t>(state.range(0));
  const auto kinds = static_cast<std::size_t>(state.range(1));
  InstanceShape shape;
  shape.agents = agents;
  shape.kinds = kinds;
  shape.levels = 3;
  shape.group_size = 5;
  shape.max_covers = 40;
  std::vector<CoveringInstance> instances;
  for (std::uint64_t seed = 0; seed < 3; ++seed)
    instances.push_back(covering_instance(seed * 104729 + agents + kinds, shape));
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("iinv-cbc-{}", getpid());
  std::filesystem::create_directories(dir);
  double prover_seconds = 0, cbc_seconds_total = 0, slowest_ratio = 1e300;
  int cbc_timeouts = 0, prover_unfinished = 0, faster = 0, compared = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < instances.size(); ++i) {
      const CoveringInstance& in = instances[i];
      auto start = Clock::now();
      std::uint64_t nodes = 0;
      const prover::Optimum o = least_of(in, prover_nodes, 0, &nodes);
      const double p = since(start);
      const CbcResult c = cbc_optimum(in, dir, cbc_seconds);
      const double s = c.seconds_taken;
      prover_seconds += p;
      cbc_seconds_total += s;
      if (!c.finished) ++cbc_timeouts;
      if (!o.complete) ++prover_unfinished;
      if (o.complete && c.finished && static_cast<double>(o.value) != c.value) {
        disagree(fmt::format("least cost {} vs CBC {}", o.value, c.value));
      }
      if (o.complete && (!c.finished || p < s)) ++faster;
      if (o.complete && c.finished) slowest_ratio = std::min(slowest_ratio, s / p);
      ++compared;
      std::size_t counts = 0;
      for (const calc::DemandGroup& g : in.problem.groups) counts += g.covers.size();
      std::cerr << fmt::format(
          "cbc {}x{} #{} ({} cover counts): ours {:.4f} s ({}, {}, {} nodes), CBC {:.4f} s ({}), ratio {:.1f}\n",
          agents, kinds, i, counts, p, o.complete ? "proved" : "did not finish", o.value, nodes, s,
          c.finished ? fmt::format("{}", c.value) : fmt::format("did not finish in {} s", cbc_seconds), s / p);
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["speedup_vs_cbc"] = cbc_seconds_total / prover_seconds;
  state.counters["worst_instance_speedup"] = slowest_ratio == 1e300 ? 0 : slowest_ratio;
  state.counters["cbc_timeouts"] = cbc_timeouts;
  state.counters["prover_unfinished"] = prover_unfinished;
  state.counters["faster_on"] = faster;
  state.counters["instances"] = compared;
}
BENCHMARK(least_vs_cbc)
    ->Args({20, 10})
    ->Args({50, 10})
    ->Args({50, 20})
    ->Args({100, 20})
    ->Args({200, 20})
    ->Args({200, 40})
    ->Args({400, 20})
    ->Args({400, 40})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
#endif

}  // namespace
}  // namespace iinv::bench
