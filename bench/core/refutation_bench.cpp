// Refuting "does R suffice?" on large covering instances, where R is the least addition less one
// instance: the LP relaxation's prices against counting alone, in the same run, each with the same node
// budget. A refutation is a lower-bound tree that the kernel then checks; a search that runs out of budget
// is counted, never treated as a refutation. The answer is known independently: R costs less than the
// least cost, which the least-cost search proved (and which matched CBC in covering_bench.cpp), so no
// installation can exist.
#include <benchmark/benchmark.h>

#include <limits>
#include <vector>

#include <fmt/format.h>

#include "covering_support.hpp"
#include "kernel/kernel.hpp"

namespace iinv::bench {
namespace {

constexpr std::uint64_t refutation_nodes = 20'000;

struct Refutation {
  bool refuted = false;
  double seconds = 0;
  std::size_t tree_nodes = 0;
};

Refutation refute(const CoveringInstance& in, const calc::ResourceCounts& extra, std::size_t lp_from_counts) {
  prover::Budget budget{refutation_nodes};
  const auto start = Clock::now();
  prover::Feasibility f = prover::find_installation(in.resources, in.problem, extra, budget, lp_from_counts);
  Refutation out;
  out.seconds = since(start);
  if (f.status == prover::Feasibility::Status::feasible) disagree("an installation with less than the least cost");
  if (f.status != prover::Feasibility::Status::infeasible) return out;
  const calc::DenseCovering dense(in.resources, in.problem, calc::Measure{extra, true});
  const kernel::KernelResult k = kernel::check_tree(dense, f.tree, 1);
  if (!k.accepted()) disagree(fmt::format("the kernel rejects a refutation: {}", k.detail));
  out.refuted = true;
  out.tree_nodes = calc::tree_size(f.tree);
  return out;
}

// range(0) agents, range(1) shared kinds: the shapes of covering_bench.cpp's CBC comparison.
void refute_one_short(benchmark::State& state) {
  InstanceShape shape;
  shape.agents = static_cast<std::size_t>(state.range(0));
  shape.kinds = static_cast<std::size_t>(state.range(1));
  shape.levels = 3;
  shape.group_size = 5;
  shape.max_covers = 40;
  struct Case {
    CoveringInstance instance;
    calc::ResourceCounts extra;
  };
  std::vector<Case> cases;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    CoveringInstance in = covering_instance(seed * 104729 + shape.agents + shape.kinds, shape);
    const prover::Optimum o = least_of(in, 20'000'000, 1);
    if (!o.complete || o.least_additions.empty() || o.least_additions.front().empty()) continue;
    calc::ResourceCounts extra = o.least_additions.front();
    auto first = extra.begin();
    if (--first->second == 0) extra.erase(first);
    cases.push_back({std::move(in), std::move(extra)});
  }
  int lp_refuted = 0, counting_refuted = 0;
  double lp_seconds = 0, counting_seconds = 0;
  std::size_t lp_tree = 0;
  for (auto _ : state) {
    for (const Case& c : cases) {
      const Refutation lp = refute(c.instance, c.extra, 0);
      const Refutation counting = refute(c.instance, c.extra, std::numeric_limits<std::size_t>::max());
      lp_refuted += lp.refuted;
      counting_refuted += counting.refuted;
      lp_seconds += lp.seconds;
      counting_seconds += counting.seconds;
      lp_tree += lp.tree_nodes;
      std::cerr << fmt::format("refute {}x{}: LP {} in {:.4f} s ({} tree nodes), counting alone {} in {:.4f} s\n",
                               shape.agents, shape.kinds, lp.refuted ? "refuted" : "ran out of budget", lp.seconds,
                               lp.tree_nodes, counting.refuted ? "refuted" : "ran out of budget", counting.seconds);
    }
  }
  const auto runs = static_cast<double>(state.iterations());
  state.counters["instances"] = static_cast<double>(cases.size());
  state.counters["lp_refuted"] = lp_refuted / runs;
  state.counters["counting_refuted"] = counting_refuted / runs;
  state.counters["lp_tree_nodes"] = static_cast<double>(lp_tree) / runs;
  state.counters["counting_time_over_lp"] = counting_seconds / lp_seconds;
}
BENCHMARK(refute_one_short)
    ->Args({20, 10})
    ->Args({100, 20})
    ->Args({200, 40})
    ->Args({400, 40})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace iinv::bench
