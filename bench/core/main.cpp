// The core benchmarks: one binary, each benchmark in its own file. Run as `core_bench --check-once FILE` it
// checks one spec file and exits instead, for the peak memory of a fresh process (fresh_process_peak.hpp);
// `--check-once-json FILE` also writes the JSON report.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string_view>

#include "check_spec.hpp"
#include "fresh_process_peak.hpp"

int main(int argc, char** argv) {
  const bool json = argc == 3 && argv[1] == iinv::bench::check_once_with_json_flag;
  if (argc == 3 && (argv[1] == iinv::bench::check_once_flag || json)) {
    std::size_t claims = 0;
    const std::string error =
        iinv::bench::check_spec_file(argv[2], claims, json ? iinv::bench::Report::json : iinv::bench::Report::none);
    if (!error.empty()) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    std::printf("%.0f\n", iinv::bench::own_peak_bytes());
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
