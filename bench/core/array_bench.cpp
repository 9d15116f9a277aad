// Reduction time for an array of 1 against one of 11,000 elements (target: ratio under 2).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>

#include "driver/check.hpp"

namespace iinv::bench {
namespace {

constexpr const char* array_spec = R"(
resource contact : sensor;
resource orientation : sensor;
resource bumper : sensor cost 3 provides contact, orientation;
resource ring : sensor cost 2 provides bumper;
resource motor : effector cost 5;
robot Big has ring, motor;
robot Small has contact, orientation, motor;
skill feel uses contact;
skill push uses motor;
protocol one { agent cell[1] : Small runs feel | push; }
protocol many { agent cell[11000] : Small runs feel | push; }
protocol host-1 { agent h[1] : Big runs feel | push; }
protocol host-11000 { agent h[11000] : Big runs feel | push; }
protocol bare-1 { agent h[1] : Small runs push; }
protocol bare-11000 { agent h[11000] : Small runs push; }
# The same two claims on one element and on 11,000: one that holds, one refuted with least additions.
claim one <= host-1;
claim not one <=0 bare-1;
claim many <= host-11000;
claim not many <=0 bare-11000;
)";

// Seconds to decide claim `claim` and compute its R*; adds the search nodes spent to `nodes`.
double seconds_to_decide(const driver::CheckedProgram& p, std::size_t claim, std::uint64_t& nodes) {
  const elab::Claim& c = p.model.claims.at(claim);
  const auto start = std::chrono::steady_clock::now();
  const prover::ClaimResult r = prover::decide_claim(p.model.resources, p.model.skills, c, *p.model.side(c.lhs),
                                                     *p.model.side(c.rhs), prover::ProverOptions{});
  const prover::DirectionResult least = prover::least_reduction(p.model.resources, p.model.skills, *p.model.side(c.lhs),
                                                                *p.model.side(c.rhs), prover::ProverOptions{});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.as_written || !r.kernel.accepted() || !least.least.complete) std::abort();
  nodes += r.nodes + least.nodes;
  return s;
}

// One element and 11,000 elements, each decided (certificate and kernel included) with R* and k*.
void array_of_1_vs_11000(benchmark::State& state) {
  const driver::CheckedProgram p = driver::load_text("array.iinv", array_spec);
  double one = 0, many = 0;
  std::uint64_t nodes_one = 0, nodes_many = 0;
  for (auto _ : state) {
    one += seconds_to_decide(p, 0, nodes_one) + seconds_to_decide(p, 1, nodes_one);
    many += seconds_to_decide(p, 2, nodes_many) + seconds_to_decide(p, 3, nodes_many);
  }
  const auto per_iteration = [&](std::uint64_t n) {
    return static_cast<double>(n) / static_cast<double>(state.iterations());
  };
  state.counters["ratio_11000_to_1"] = many / one;
  state.counters["nodes_1"] = per_iteration(nodes_one);
  state.counters["nodes_11000"] = per_iteration(nodes_many);
  state.counters["ratio_target_below"] = 2;
}
BENCHMARK(array_of_1_vs_11000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace iinv::bench
