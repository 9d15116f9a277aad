// The set cover the prover could not decide: an agent that needs every one of 20 to 60 base kinds, which
// resources provide 2 to 5 at a time, so its demand has far more minimal covers than can be listed and
// the prover grows a list by pricing (src/prover/cover_generation.cpp). Per instance: `iinv reduce`'s
// work (least_reduction: R* with every tie) and two claims that `iinv check` decides with kernel-checked
// certificates (`need <= base + R minimal` for the first R*, and `need <= base + R` less its dearest
// resource, refuted), against CBC in this process on the placement integer program of the same question
// (placement_ilp.hpp), its every least R* by re-solving with each found cut off. The answers must agree:
// a difference aborts the run; an instance the prover leaves unknown is counted (`undecided`). Target:
// every instance decided in under a second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <set>

#include <fmt/format.h>

#include "covering_support.hpp"
#include "driver/check.hpp"
#include "placement_ilp.hpp"
#include "prover/claims.hpp"
#include "set_cover_spec.hpp"

namespace iinv::bench {
namespace {

struct Shape {
  std::size_t kinds, providers, lo, hi, supplied;
  bool second;
};

// Twelve shapes: 20 to 60 kinds, 2 to 5 kinds per provider, with and without B's free providers and a
// second agent that needs half the kinds.
const Shape shapes[] = {
    {20, 30, 3, 3, 0, false}, {30, 45, 2, 4, 0, false}, {40, 60, 3, 3, 0, false}, {40, 60, 3, 3, 3, false},
    {40, 60, 2, 5, 0, true},  {50, 75, 3, 5, 2, false}, {60, 90, 3, 3, 0, false}, {60, 90, 2, 5, 4, true},
    {25, 40, 2, 3, 1, true},  {35, 50, 4, 5, 0, false}, {45, 70, 3, 4, 3, true},  {55, 80, 2, 4, 0, false},
};

// IINV_SET_COVER_ONLY=N runs only instance #N of `shapes` (for profiling one instance).
bool skipped(std::size_t i) {
  const char* only = std::getenv("IINV_SET_COVER_ONLY");
  return only && *only && std::to_string(i) != only;
}

calc::ClaimStatement claim_of(const std::string& from, const std::string& to, const calc::ResourceCounts& r,
                              bool minimal) {
  calc::ClaimStatement c;
  c.lhs = from;
  c.rhs = to;
  c.text = from + " <= " + to;
  c.additions = r;
  c.minimal = minimal;
  return c;
}

void set_cover(benchmark::State& state) {
  double worst_prover = 0, prover_total = 0, cbc_total = 0;
  int instances = 0, undecided = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < std::size(shapes); ++i) {
      if (skipped(i)) continue;
      const Shape& s = shapes[i];
      SetCoverShape shape{s.kinds, s.providers, s.lo, s.hi, s.supplied, s.second};
      const SetCoverSpec spec = set_cover_spec(1000 + i, shape);
      driver::CheckedProgram p = driver::load_text("set-cover.iinv", spec.text);
      if (p.input_errors()) disagree("the generated spec has input errors");
      const calc::ResourceTable& r = p.model.resources;
      const calc::Protocol need = *p.model.side("need");
      const calc::Protocol base = *p.model.side("base");
      prover::ProverOptions options;
      auto start = Clock::now();
      const prover::DirectionResult d = prover::least_reduction(r, p.model.skills, need, base, options);
      const double reduce_seconds = since(start);
      if (d.unknown || !d.least.complete) {
        // Flagged, never wrong; counted and shown, so the table says where the pricing falls short.
        std::cerr << fmt::format("set cover #{:2} {} kinds x {} providers: R* not decided in {:.3f} s ({})\n", i,
                                 s.kinds, s.providers, reduce_seconds, d.unknown_reason);
        ++undecided;
        continue;
      }
      const calc::ResourceCounts least = d.least.least_additions.front();
      calc::ResourceCounts short_of = least;
      const auto dearest = std::max_element(short_of.begin(), short_of.end(), [&](const auto& a, const auto& b) {
        return r[a.first].cost < r[b.first].cost;
      });
      short_of.erase(dearest->first);
      start = Clock::now();
      const prover::ClaimResult minimal =
          prover::decide_claim(r, p.model.skills, claim_of("need", "base", least, true), need, base, options);
      const prover::ClaimResult refuted =
          prover::decide_claim(r, p.model.skills, claim_of("need", "base", short_of, false), need, base, options);
      const double check_seconds = since(start);
      if (minimal.verdict != prover::Verdict::holds || !minimal.kernel.accepted()) disagree("R* minimal not proved");
      if (refuted.verdict != prover::Verdict::refuted || !refuted.kernel.accepted())
        disagree("R* less one not refuted");
      const CbcAll cbc = cbc_every_least_addition(r, d.problem, 60);
      if (!cbc.finished) disagree(fmt::format("instance {}: CBC did not finish", i));
      if (static_cast<double>(d.least.value) != cbc.value) {
        disagree(fmt::format("instance {}: least cost {} vs CBC {}", i, d.least.value, cbc.value));
      }
      const std::set<calc::ResourceCounts> ours(d.least.least_additions.begin(), d.least.least_additions.end());
      const std::set<calc::ResourceCounts> theirs(cbc.least.begin(), cbc.least.end());
      if (!d.least.alternatives_capped && ours != theirs) disagree(fmt::format("instance {}: the R* lists differ", i));
      std::cerr << fmt::format(
          "set cover #{:2} {} kinds x {} providers ({}-{} each, B {} free, {} agent(s)): R* cost {} ({} tie(s), {} "
          "covers "
          "listed): reduce {:.3f} s, check 2 claims {:.3f} s; CBC every R* {:.3f} s\n",
          i, s.kinds, s.providers, s.lo, s.hi, s.supplied, s.second ? 2 : 1, d.least.value, ours.size(),
          d.problem.groups.empty() ? 0 : d.problem.groups[0].covers.size(), reduce_seconds, check_seconds, cbc.seconds);
      worst_prover = std::max(worst_prover, reduce_seconds + check_seconds);
      prover_total += reduce_seconds + check_seconds;
      cbc_total += cbc.seconds;
      ++instances;
    }
  }
  state.counters["instances"] = instances;
  state.counters["undecided"] = undecided;
  state.counters["slowest_instance_s"] = worst_prover;
  state.counters["cbc_over_prover"] = cbc_total / prover_total;
}
BENCHMARK(set_cover)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace iinv::bench
