// Parse+check throughput on a large generated spec (target: at least 10 MB of spec text a second), and the
// peak memory of one check of it (target: under 10 times the spec's size).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "check_spec.hpp"
#include "fresh_process_peak.hpp"
#include "large_spec.hpp"

namespace iinv::bench {
namespace {

// The generated spec in a file of its own, removed when the benchmark ends.
struct SpecFile {
  std::filesystem::path path;
  std::size_t bytes = 0;
  SpecFile(std::size_t size, int shape)
      : path(std::filesystem::temp_directory_path() / ("iinv-wide-" + std::to_string(::getpid()) + ".iinv")) {
    // The text without comments is cut from a generated one twice its size, so that it holds about `size`.
    const std::string text = shape == 2   ? issue_shaped_spec(size)
                             : shape == 1 ? without_comments(large_spec(2 * size))
                                          : large_spec(size);
    std::ofstream(path, std::ios::binary) << text;
    bytes = text.size();
  }
  ~SpecFile() { std::remove(path.c_str()); }
};

// range(0): the spec's size; range(1): the shape: 0 the bundled specs' (large_spec.cpp), 1 the same
// declarations without comments (about twice as many per byte), 2 the issue's (issue_shaped_spec: 9 claims
// per kilobyte, where the bundled shape has 1.7).
void parse_and_check(benchmark::State& state) {
  // The text is read from a file, as `iinv check` reads it.
  const SpecFile spec(static_cast<std::size_t>(state.range(0)), static_cast<int>(state.range(1)));
  const double text_bytes = static_cast<double>(spec.bytes);
  std::size_t claims = 0;
  // One untimed pass first. The first pass of a process pays for the kernel mapping a fresh heap (on the
  // 2-core VM this was measured on, a page fault costs ~9 us and the first pass at 4 MB spent a third of
  // its time in them), and the later ones reuse the pages malloc kept. Without it the 1 MB case averaged
  // five passes, one of them cold, while the 4 MB case (one pass takes more than min_time) was all cold:
  // the curve looked steeper than the algorithms are. first_pass_MB_per_s reports the cold pass.
  // CPU time, as the benchmark's own rate (the machine is shared: wall time says more about the others).
  const std::clock_t cold_start = std::clock();
  if (std::string error = check_spec_file(spec.path, claims); !error.empty()) {
    state.SkipWithError(error.c_str());
    return;
  }
  const double cold_seconds = static_cast<double>(std::clock() - cold_start) / CLOCKS_PER_SEC;
  for (auto _ : state) {
    if (std::string error = check_spec_file(spec.path, claims); !error.empty()) {
      state.SkipWithError(error.c_str());
      return;
    }
  }
  // The peak of one check in a fresh process, as `iinv check F` runs it: the text itself and the process's
  // own footprint (code and libraries) included.
  const double peak = peak_of_check_in_fresh_process(spec.path);
  const double peak_json = peak_of_check_in_fresh_process(spec.path, true);
  if (peak < 0 || peak_json < 0) {
    state.SkipWithError("the check in a fresh process failed");
    return;
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * spec.bytes));
  state.counters["claims"] = static_cast<double>(claims);
  state.counters["first_pass_MB_per_s"] = text_bytes / 1048576.0 / cold_seconds;
  state.counters["MB_per_s_target"] = 10;
  state.counters["peak_MB"] = peak / 1048576.0;
  state.counters["peak_memory_per_spec_byte"] = peak / text_bytes;  // the target is under 10
  state.counters["json_report_peak_per_spec_byte"] = peak_json / text_bytes;
}
BENCHMARK(parse_and_check)
    ->Args({1 << 20, 0})
    ->Args({4 << 20, 0})
    ->Args({10 << 20, 0})
    ->Args({1 << 20, 1})
    ->Args({4 << 20, 1})
    ->Args({10 << 20, 1})
    ->Args({1 << 20, 2})
    ->Args({4 << 20, 2})
    ->Args({10 << 20, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace iinv::bench
