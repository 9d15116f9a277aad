#pragma once
/// One check of a spec file, as `iinv check F` does it, for the throughput and peak-memory benchmarks.
#include <cstddef>
#include <filesystem>
#include <string>

namespace iinv::bench {

/// Reads the file, loads, elaborates and decides every claim, the kernel re-checking every certificate, and
/// releases each claim's evidence once decided (as `iinv check` does for its text report). Returns an error
/// message, or empty when every claim came out as written; `claims` is how many were decided.
std::string check_spec_file(const std::filesystem::path& file, std::size_t& claims);

}  // namespace iinv::bench
