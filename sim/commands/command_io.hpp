#pragma once
/// What every `iinv sim` command shares: `--shard k/N`, the terminal progress line, and results written
/// atomically (a temporary file renamed into place, so a reader never sees half a result).
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/runner/trial_pool.hpp"

namespace iinv::sim {

/// Parses "k/N" with 0 <= k < N; a CLI::ValidationError naming --shard otherwise.
Shard parse_shard(const std::string& text);

/// A progress line on stderr when it is a terminal (trials done, rate, time left); empty otherwise.
std::function<void(std::uint64_t)> progress_line(std::uint64_t total, const std::string& what);

/// Writes `text` to `path` atomically; on failure prints the reason and throws CLI::RuntimeError(2).
void write_text_atomically(const std::string& path, const std::string& text);

/// `json` to `path` (atomically), or to stdout when `path` is empty.
void emit_json(const nlohmann::json& json, const std::string& path);

/// Reads a JSON results file; on failure prints `path: error: ...` and throws CLI::RuntimeError(2).
nlohmann::json read_json_file(const std::string& path);

}  // namespace iinv::sim
