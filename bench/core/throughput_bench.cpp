// Parse+check throughput on a large generated spec (target: at least 10 MB of spec text a second).
#include <benchmark/benchmark.h>

#include <chrono>

#include "driver/check.hpp"
#include "large_spec.hpp"

namespace iinv::bench {
namespace {

void parse_and_check(benchmark::State& state) {
  const std::string text = large_spec(static_cast<std::size_t>(state.range(0)));
  std::size_t claims = 0, not_as_written = 0;
  for (auto _ : state) {
    driver::CheckedProgram p = driver::load_text("large.iinv", text);
    if (p.input_errors()) {
      state.SkipWithError("the generated spec has input errors");
      return;
    }
    driver::decide_all(p, prover::ProverOptions{});
    claims = p.claims.size();
    not_as_written = 0;
    // The generator's claims are random: whether each comes out as written does not change the work done,
    // but every certificate must pass the kernel.
    for (const driver::CheckedClaim& c : p.claims) {
      if (!c.result.kernel.accepted()) {
        state.SkipWithError(("kernel rejected: " + c.source->text).c_str());
        return;
      }
      if (!c.result.as_written) ++not_as_written;
    }
    benchmark::DoNotOptimize(p);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.counters["claims"] = static_cast<double>(claims);
  state.counters["not_as_written"] = static_cast<double>(not_as_written);
  state.counters["MB_per_s_target"] = 10;
}
BENCHMARK(parse_and_check)->Arg(1 << 20)->Arg(4 << 20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace iinv::bench

