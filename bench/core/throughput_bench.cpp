// Parse+check throughput on a large generated spec (target: at least 10 MB of spec text a second).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "driver/check.hpp"
#include "large_spec.hpp"

namespace iinv::bench {
namespace {

// What `iinv check F` does with one file: read it, load, elaborate, decide every claim, the kernel re-checking
// every certificate. Returns an error message, or empty when every claim came out as written.
std::string check_once(const std::filesystem::path& file, std::size_t& claims) {
  driver::CheckedProgram p = driver::load(file);
  if (p.input_errors()) {
    for (const diag::Diagnostic& d : p.diags.items()) {
      if (d.severity == diag::Severity::error) return "the generated spec has input errors: " + d.message;
    }
  }
  // As `iinv check` does for its text report: once a claim is decided (and would have been shown), its
  // evidence is released.
  driver::decide_all(p, prover::ProverOptions{},
                     [](const driver::CheckedProgram&, driver::CheckedClaim& c) { driver::release_evidence(c); });
  claims = p.claims.size();
  // Every claim of the generator comes out as written (large_spec.cpp), and every certificate passes
  // the kernel: anything else means the check did other work than `iinv check` would.
  for (const driver::CheckedClaim& c : p.claims) {
    if (!c.result.kernel.accepted()) return "kernel rejected: " + c.source->text;
    if (!c.result.as_written) return "not as written: " + c.source->text;
  }
  benchmark::DoNotOptimize(p);
  return {};
}

// The process's peak resident memory since the last reset_peak_memory, in bytes (Linux: VmHWM, reset by
// writing 5 to clear_refs); 0 where the kernel does not offer it.
void reset_peak_memory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) * 1024.0;  // "VmHWM:   1234 kB"
  }
  return 0;
}

// The generated spec in a file of its own, removed when the benchmark ends.
struct SpecFile {
  std::filesystem::path path;
  std::size_t bytes = 0;
  explicit SpecFile(std::size_t size)
      : path(std::filesystem::temp_directory_path() / ("iinv-wide-" + std::to_string(::getpid()) + ".iinv")) {
    const std::string text = large_spec(size);
    std::ofstream(path, std::ios::binary) << text;
    bytes = text.size();
  }
  ~SpecFile() { std::remove(path.c_str()); }
};

void parse_and_check(benchmark::State& state) {
  // The text is read from a file, as `iinv check` reads it, so that the peak counts what the check holds and
  // not the generator's copy too.
  const SpecFile spec(static_cast<std::size_t>(state.range(0)));
  std::size_t claims = 0;
  reset_peak_memory();
  const double text_bytes = static_cast<double>(spec.bytes);
  // One untimed pass first. The first pass of a process pays for the kernel mapping a fresh heap (on the
  // 2-core VM this was measured on, a page fault costs ~9 us and the first pass at 4 MB spent a third of
  // its time in them), and the later ones reuse the pages malloc kept. Without it the 1 MB case averaged
  // five passes, one of them cold, while the 4 MB case (one pass takes more than min_time) was all cold:
  // the curve looked steeper than the algorithms are. first_pass_MB_per_s reports the cold pass.
  // CPU time, as the benchmark's own rate (the machine is shared: wall time says more about the others).
  const std::clock_t cold_start = std::clock();
  if (std::string error = check_once(spec.path, claims); !error.empty()) {
    state.SkipWithError(error.c_str());
    return;
  }
  const double cold_seconds = static_cast<double>(std::clock() - cold_start) / CLOCKS_PER_SEC;
  for (auto _ : state) {
    if (std::string error = check_once(spec.path, claims); !error.empty()) {
      state.SkipWithError(error.c_str());
      return;
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * spec.bytes));
  state.counters["claims"] = static_cast<double>(claims);
  state.counters["first_pass_MB_per_s"] = text_bytes / 1048576.0 / cold_seconds;
  state.counters["MB_per_s_target"] = 10;
  // Peak memory over the spec's size (the text itself included): the target is under 10.
  state.counters["peak_memory_per_spec_byte"] = peak_memory_bytes() / text_bytes;
}
BENCHMARK(parse_and_check)->Arg(1 << 20)->Arg(4 << 20)->Arg(10 << 20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace iinv::bench
