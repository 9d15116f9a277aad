// Exact least additions on generated covering instances with `provides` chains: against brute force over
// every agent's covers (up to 8 agents; target 100x faster), and against CBC on an integer program of the
// same problem (tens to hundreds of agents; target: faster on every instance). The answers must agree
// every time: a difference aborts the run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <unistd.h>

#include "instances.hpp"
#include "prover/brute_force.hpp"
#include "prover/search.hpp"

namespace iinv::bench {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

prover::Optimum least_of(const CoveringInstance& in) {
  prover::Budget budget{20'000'000};
  return prover::minimize(in.resources, in.problem, calc::Measure{{}, false}, budget);
}

[[noreturn]] void disagree(const std::string& what) {
  std::cerr << "DIFFERENT ANSWERS: " << what << "\n";
  std::abort();
}

// range(0) agents; ten instances per size, in groups of two identical agents over eight kinds. The
// baseline tries every agent on every cover, without using the symmetry of identical agents.
void least_vs_brute_force(benchmark::State& state) {
  const auto agents = static_cast<std::size_t>(state.range(0));
  std::vector<CoveringInstance> instances;
  for (std::uint64_t seed = 0; seed < 10; ++seed) instances.push_back(covering_instance(seed * 7919 + agents, agents, 8, 2));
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

#ifdef IINV_CBC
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

// CBC's optimum, or -1 when it reports none.
double cbc_optimum(const CoveringInstance& in, const std::filesystem::path& dir) {
  const auto lp = dir / "instance.lp";
  const auto solution = dir / "solution.txt";
  std::ofstream(lp) << lp_of(in);
  const std::string command = fmt::format("'{}' '{}' solve solu '{}' > /dev/null 2>&1", IINV_CBC, lp.string(), solution.string());
  if (std::system(command.c_str()) != 0) return -1;
  std::ifstream in_file(solution);
  std::string line;
  std::getline(in_file, line);  // "Optimal - objective value 123.00000000"
  const auto at = line.find("objective value");
  if (line.rfind("Optimal", 0) != 0 || at == std::string::npos) return -1;
  return std::stod(line.substr(at + 15));
}

// range(0) agents, range(1) shared kinds; five instances each, groups of five identical agents.
void least_vs_cbc(benchmark::State& state) {
  const auto agents = static_cast<std::size_t>(state.range(0));
  const auto kinds = static_cast<std::size_t>(state.range(1));
  std::vector<CoveringInstance> instances;
  for (std::uint64_t seed = 0; seed < 5; ++seed) instances.push_back(covering_instance(seed * 104729 + agents + kinds, agents, kinds, 5));
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("iinv-cbc-{}", getpid());
  std::filesystem::create_directories(dir);
  double prover_seconds = 0, cbc_seconds = 0, slowest_ratio = 1e300;
  for (auto _ : state) {
    for (const CoveringInstance& in : instances) {
      auto start = Clock::now();
      const prover::Optimum o = least_of(in);
      const double p = since(start);
      start = Clock::now();
      const double c = cbc_optimum(in, dir);
      const double s = since(start);
      prover_seconds += p;
      cbc_seconds += s;
      slowest_ratio = std::min(slowest_ratio, s / p);
      if (!o.complete) disagree("the prover ran out of budget");
      if (c < 0) disagree("CBC found no optimum");
      if (static_cast<double>(o.value) != c) disagree(fmt::format("least cost {} vs CBC {}", o.value, c));
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["speedup_vs_cbc"] = cbc_seconds / prover_seconds;
  state.counters["worst_instance_speedup"] = slowest_ratio;
}
BENCHMARK(least_vs_cbc)
    ->Args({20, 10})->Args({50, 20})->Args({100, 20})->Args({200, 30})->Args({400, 40})
    ->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

}  // namespace
}  // namespace iinv::bench
