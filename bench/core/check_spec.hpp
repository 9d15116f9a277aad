#pragma once
/// One check of a spec file, as `iinv check F` does it, for the throughput and peak-memory benchmarks.
#include <cstddef>
#include <filesystem>
#include <string>

namespace iinv::bench {

/// What a check writes besides deciding: nothing (the text report's work is small), or the JSON report
/// (`iinv check --format json`), claim by claim, to /dev/null.
enum class Report { none, json };

/// Reads the file, loads, elaborates and decides every claim, the kernel re-checking every certificate, and
/// releases each claim's evidence once decided and written (as `iinv check` does). Returns an error message,
/// or empty when every claim came out as written; `claims` is how many were decided. `jobs`: the threads
/// deciding claims (`iinv check -j`).
std::string check_spec_file(const std::filesystem::path& file, std::size_t& claims, Report report = Report::none,
                            std::size_t jobs = 1);

}  // namespace iinv::bench
