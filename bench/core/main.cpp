// The core benchmarks: one binary, each benchmark in its own file.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
