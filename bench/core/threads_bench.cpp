// `iinv check -j 2` against `-j 1` on the same spec in the same run: the wall-clock speed-up of deciding a
// file's claims on two threads (src/driver/decide_in_parallel.cpp). Loading and elaborating stay on one
// thread, and a spec whose claims take under half a millisecond each is decided on one thread whatever -j
// says (driver::ThreadPolicy), so these wide shapes should show a ratio of about 1: the bench is there to
// catch threads that cost more than they save. Wall time, not CPU time: the threads' CPU time adds up to at
// least one thread's.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "check_spec.hpp"
#include "large_spec.hpp"

namespace iinv::bench {
namespace {

double wall_seconds_of_check(const std::filesystem::path& file, std::size_t jobs, std::size_t& claims,
                             benchmark::State& state) {
  const auto start = std::chrono::steady_clock::now();
  if (std::string error = check_spec_file(file, claims, Report::none, jobs); !error.empty()) {
    state.SkipWithError(error.c_str());
    return 0;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// range(0): the spec's size; range(1): 0 the bundled specs' shape, 2 the issue's (throughput_bench.cpp).
void check_on_two_threads(benchmark::State& state) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("iinv-threads-" + std::to_string(::getpid()) + ".iinv");
  const std::size_t size = static_cast<std::size_t>(state.range(0));
  std::ofstream(path, std::ios::binary) << (state.range(1) == 2 ? issue_shaped_spec(size) : large_spec(size));
  std::size_t claims = 0;
  double one = 0, two = 0;
  for (auto _ : state) {
    // Alternated, so that what else runs on the machine weighs on both alike.
    one += wall_seconds_of_check(path, 1, claims, state);
    two += wall_seconds_of_check(path, 2, claims, state);
  }
  std::remove(path.c_str());
  state.counters["claims"] = static_cast<double>(claims);
  state.counters["one_thread_s"] = one / static_cast<double>(state.iterations());
  state.counters["two_threads_s"] = two / static_cast<double>(state.iterations());
  state.counters["speedup"] = two > 0 ? one / two : 0;
}
BENCHMARK(check_on_two_threads)->Args({4 << 20, 0})->Args({4 << 20, 2})->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace iinv::bench
