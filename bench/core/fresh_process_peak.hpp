#pragma once
/// The peak resident memory of one check of a spec, measured in a fresh process.
///
/// Why not in the benchmark's own process: what earlier benchmarks allocated and freed stays in its heap,
/// fragmented (glibc also raises its mmap threshold after a large block is freed), so the same check peaked
/// 15 % higher there than in a fresh `iinv check`, by an amount that depended on which benchmarks ran first.
#include <filesystem>
#include <string_view>

namespace iinv::bench {

/// core_bench run as `core_bench FLAG FILE` checks FILE once, prints own_peak_bytes() and exits (main.cpp);
/// with the second flag it also writes the JSON report.
inline constexpr std::string_view check_once_flag = "--check-once";
inline constexpr std::string_view check_once_with_json_flag = "--check-once-json";

/// This process's peak resident memory in bytes (Linux: VmHWM), or a negative number where unknown.
double own_peak_bytes();

/// Runs this executable with check_once_flag (or check_once_with_json_flag) on the file and returns the
/// child's peak resident memory in bytes, or a negative number when the child could not run or failed.
double peak_of_check_in_fresh_process(const std::filesystem::path& spec, bool with_json_report = false);

}  // namespace iinv::bench
