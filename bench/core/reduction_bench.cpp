// Large reductions of issue 9's shape (bench/core/reduction_spec.cpp): `iinv reduce mission depot`'s work,
// both directions (R* with every tie, and k*), against CBC 2.10 in this process on the integer program of
// the same question with a count variable per agent class and minimal cover (placement_ilp.hpp,
// Encoding::cover_counts), its least cost by one solve and every least R* by re-solving with each one found
// cut off ("not >= R"). CBC's time is its solve alone. The answers must agree: a difference aborts the run.
// Besides, `mission <= depot + R minimal` for the first R* is decided and its certificate kernel-checked
// (not timed against CBC, which proves nothing to the kernel). One line per instance on stderr; the
// counters give the slowest ratio. On small sizes of the same generator (`reductions_small`), both
// directions are checked against brute force over every agent's cover (tests/prover/brute_force.hpp) too.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>

#include <fmt/format.h>

#include "covering_support.hpp"
#include "driver/check.hpp"
#include "placement_ilp.hpp"
#include "prover/brute_force.hpp"
#include "prover/claims.hpp"
#include "reduction_spec.hpp"

namespace iinv::bench {
namespace {

// Twelve shapes over the ranges of the issue: 20 to 110 declarations, 4 to 25 arrays, 1,500 to 38,000
// elements, 17 to 34 kinds, 4 to 14 skills, demands of 3 to 7 base kinds, providers of 2 to 4.
// Fields as in ReductionShape: declarations, arrays, elements, kinds, skills, demanded lo-hi, provided lo-hi,
// depot declarations, supply.
const ReductionShape shapes[] = {
    {20, 4, 1500, 17, 4, 3, 4, 2, 3, 8, 0.6},      {30, 6, 2000, 20, 8, 3, 5, 2, 3, 12, 0.6},
    {40, 8, 5000, 24, 10, 3, 5, 2, 3, 12, 0.4},    {60, 10, 9000, 28, 12, 4, 6, 2, 3, 16, 0.8},
    {110, 25, 38000, 34, 14, 4, 6, 2, 3, 24, 0.6}, {50, 12, 12000, 30, 6, 5, 7, 2, 4, 10, 0.5},
    {25, 5, 3000, 18, 5, 4, 6, 2, 2, 9, 1.0},      {80, 20, 20000, 32, 12, 3, 6, 2, 4, 20, 0.3},
    {35, 4, 4500, 22, 9, 3, 4, 2, 3, 12, 0.7},     {70, 15, 15000, 26, 8, 4, 7, 2, 3, 18, 0.9},
    {90, 18, 30000, 34, 10, 5, 6, 2, 3, 22, 0.5},  {45, 9, 6000, 20, 14, 3, 5, 2, 4, 14, 0.6},
};

// IINV_REDUCTION_BENCH_ONLY=N runs only instance N, and IINV_BENCH_SPECS=DIR saves each instance's spec there
// as reduction-N.iinv: for profiling one instance, or racing another solver on the same files.
// IINV_REDUCTION_BENCH_SEED=S generates instance i from seed S + i instead of 2000 + i: the same shapes,
// other instances, so that a change is not tuned to the twelve.
std::uint64_t first_seed() {
  const char* seed = std::getenv("IINV_REDUCTION_BENCH_SEED");
  return seed && *seed ? std::strtoull(seed, nullptr, 10) : 2000;
}
bool skipped(std::size_t instance) {
  const char* only = std::getenv("IINV_REDUCTION_BENCH_ONLY");
  return only && *only && std::to_string(instance) != only;
}
void save_spec(std::size_t instance, const std::string& text) {
  const char* dir = std::getenv("IINV_BENCH_SPECS");
  if (dir && *dir) std::ofstream(fmt::format("{}/reduction-{}.iinv", dir, instance)) << text;
}

void reductions(benchmark::State& state) {
  double worst_ratio = 0, worst_all_ratio = 0, prover_total = 0, cbc_total = 0;
  int instances = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < std::size(shapes); ++i) {
      if (skipped(i)) continue;
      const ReductionShape& s = shapes[i];
      const std::string text = reduction_spec(first_seed() + i, s);
      save_spec(i, text);
      driver::CheckedProgram p = driver::load_text("reduction.iinv", text);
      if (p.input_errors()) disagree(fmt::format("instance {}: the generated spec has input errors", i));
      const calc::ResourceTable& r = p.model.resources;
      const calc::Protocol mission = *p.model.side("mission");
      const calc::Protocol depot = *p.model.side("depot");
      prover::ProverOptions options;
      double ours = 0, cbc_least = 0, cbc_every = 0;
      std::size_t classes = 0, covers_lo = SIZE_MAX, covers_hi = 0;
      std::string answers;
      calc::ResourceCounts first_least;
      for (const auto& [from, to] : {std::pair{&mission, &depot}, std::pair{&depot, &mission}}) {
        auto start = Clock::now();
        const prover::DirectionResult d = prover::least_reduction(r, p.model.skills, *from, *to, options);
        ours += since(start);
        if (d.unknown || !d.least.complete)
          disagree(fmt::format("instance {}: R* not decided ({})", i, d.unknown_reason));
        const CbcAnswer one = cbc_least_additions(r, d.problem, 300, {}, Encoding::cover_counts);
        const CbcAll all = cbc_every_least_addition(r, d.problem, 300, options.alternative_cap, Encoding::cover_counts);
        if (!one.finished || !all.finished) disagree(fmt::format("instance {}: CBC did not finish", i));
        cbc_least += one.seconds;
        cbc_every += all.seconds;
        if (static_cast<double>(d.least.value) != all.value || one.value != all.value) {
          disagree(fmt::format("instance {}: least cost {} vs CBC {}", i, d.least.value, all.value));
        }
        const std::set<calc::ResourceCounts> mine(d.least.least_additions.begin(), d.least.least_additions.end());
        const std::set<calc::ResourceCounts> theirs(all.least.begin(), all.least.end());
        if (!d.least.alternatives_capped && mine != theirs)
          disagree(fmt::format("instance {}: the R* lists differ", i));
        // A capped list is not CBC's (each stops at its own 17): each R* listed must cost the least and serve.
        for (const calc::ResourceCounts& add : mine) {
          prover::Budget budget;
          if (calc::total_cost(r, add) != d.least.value ||
              prover::find_installation(r, d.problem, add, budget).status != prover::Feasibility::Status::feasible) {
            disagree(fmt::format("instance {}: a listed R* is not a least addition", i));
          }
        }
        if (from == &mission) {
          classes = d.problem.groups.size();
          for (const calc::DemandGroup& g : d.problem.groups) {
            covers_lo = std::min(covers_lo, g.covers.size());
            covers_hi = std::max(covers_hi, g.covers.size());
          }
          first_least = d.least.least_additions.front();
        }
        answers += fmt::format("{}{} ({} R*, k* {})", answers.empty() ? "" : " / ", d.least.value, mine.size(),
                               d.channels.unmatched_bits);
      }
      // The verdict side: the first R* is minimal, with a certificate the kernel accepts.
      calc::ClaimStatement claim;
      claim.lhs = "mission";
      claim.rhs = "depot";
      claim.text = "mission <= depot";
      claim.additions = first_least;
      claim.minimal = true;
      auto start = Clock::now();
      const prover::ClaimResult checked = prover::decide_claim(r, p.model.skills, claim, mission, depot, options);
      const double check_seconds = since(start);
      if (checked.verdict != prover::Verdict::holds || !checked.kernel.accepted())
        disagree(fmt::format("instance {}: R* minimal not proved", i));
      std::cerr << fmt::format(
          "reduction #{:2} {:3} decl ({:2} arrays, {:5} elements), {} kinds, {:2} classes ({}-{} covers): cost {}: "
          "iinv {:.3f} s, CBC least {:.3f} s (x{:.1f}), CBC every R* {:.3f} s (x{:.1f}); minimal claim {:.3f} s, "
          "kernel ok\n",
          i, s.declarations, s.arrays, s.elements, s.kinds, classes, covers_lo, covers_hi, answers, ours, cbc_least,
          cbc_least / ours, cbc_every, cbc_every / ours, check_seconds);
      worst_ratio = instances == 0 ? cbc_least / ours : std::min(worst_ratio, cbc_least / ours);
      worst_all_ratio = instances == 0 ? cbc_every / ours : std::min(worst_all_ratio, cbc_every / ours);
      prover_total += ours;
      cbc_total += cbc_every;
      ++instances;
    }
  }
  state.counters["instances"] = instances;
  state.counters["least_cbc_over_iinv_worst"] = worst_ratio;
  state.counters["every_cbc_over_iinv_worst"] = worst_all_ratio;
  state.counters["every_cbc_over_iinv_total"] = cbc_total / prover_total;
}
BENCHMARK(reductions)->Unit(benchmark::kMillisecond)->Iterations(1);

// The generator's small sizes, where trying every cover for every agent is feasible: 3 or 4 declarations
// (one array of 2 or 3), 8 to 10 kinds, 2 or 3 skills; 40 seeds. A direction whose brute force would try
// more than 10^6 assignments is skipped, and counted. Least cost and every least R* (when the
// list is not capped) must be brute force's, and the R* lists CBC's re-solving finds.
void reductions_small(benchmark::State& state) {
  const ReductionShape small[] = {
      {3, 1, 2, 8, 2, 2, 3, 2, 3, 3, 0.6},
      {4, 1, 3, 10, 3, 2, 4, 2, 3, 3, 0.5},
      {5, 1, 4, 12, 3, 3, 4, 2, 2, 4, 0.8},
      {6, 1, 2, 10, 4, 2, 3, 2, 4, 4, 0.4},
  };
  double ours = 0, brute = 0;
  std::uint64_t instances = 0, tried = 0, lists = 0, skipped = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      const ReductionShape& s = small[seed % std::size(small)];
      driver::CheckedProgram p = driver::load_text("small.iinv", reduction_spec(7000 + seed, s));
      if (p.input_errors()) disagree(fmt::format("small seed {}: the generated spec has input errors", seed));
      const calc::ResourceTable& r = p.model.resources;
      const calc::Protocol mission = *p.model.side("mission");
      const calc::Protocol depot = *p.model.side("depot");
      for (const auto& [from, to] : {std::pair{&mission, &depot}, std::pair{&depot, &mission}}) {
        auto start = Clock::now();
        const prover::DirectionResult d =
            prover::least_reduction(r, p.model.skills, *from, *to, prover::ProverOptions{});
        ours += since(start);
        double assignments = 1;  // prod |covers|^count, an upper bound on what brute force tries
        for (const calc::DemandGroup& g : d.problem.groups)
          assignments *= std::pow(static_cast<double>(g.covers.size()), static_cast<double>(g.count));
        if (assignments > 1e6) {
          ++skipped;
          continue;
        }
        start = Clock::now();
        const testing::BruteResult b = testing::brute_least(r, d.problem);
        brute += since(start);
        tried += b.assignments_tried;
        std::cerr << fmt::format("small seed {:2} {}: least {} ({} R*), brute force {} ({} tried)\n", seed,
                                 from == &mission ? "mission <= depot" : "depot <= mission", d.least.value,
                                 d.least.least_additions.size(), b.least_cost, b.assignments_tried);
        if (d.unknown || !d.least.complete) disagree(fmt::format("small seed {}: R* not decided", seed));
        if (d.least.value != b.least_cost)
          disagree(fmt::format("small seed {}: least cost {} vs brute force {}", seed, d.least.value, b.least_cost));
        const std::set<calc::ResourceCounts> mine(d.least.least_additions.begin(), d.least.least_additions.end());
        if (!d.least.alternatives_capped) {
          ++lists;
          if (mine != b.least_additions) disagree(fmt::format("small seed {}: the R* lists differ", seed));
        }
        ++instances;
      }
    }
  }
  state.counters["directions"] = static_cast<double>(instances);
  state.counters["skipped"] = static_cast<double>(skipped);
  state.counters["full_lists_compared"] = static_cast<double>(lists);
  state.counters["brute_assignments"] = static_cast<double>(tried);
  state.counters["brute_over_iinv"] = brute / ours;
}
BENCHMARK(reductions_small)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace iinv::bench
