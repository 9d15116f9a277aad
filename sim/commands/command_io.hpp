#pragma once
/// What every `iinv sim` command shares: `--shard k/N`, the terminal progress line, and results written
/// atomically (a temporary file renamed into place, so a reader never sees half a result).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/commands/results_merge.hpp"
#include "sim/runner/trial_pool.hpp"

namespace iinv::sim {

/// Parses "k/N" with 0 <= k < N; a CLI::ValidationError naming --shard otherwise.
Shard parse_shard(const std::string& text);

/// The trials this process runs: `--shard k/N` as given, or under mpirun rank k of N (both at once: an
/// error, CLI::RuntimeError(2)).
Shard trial_shard(const std::string& shard_option);

/// What a command writes: its own results when they are one shard of a --shard split, otherwise the whole
/// run's (under mpirun, merged on rank 0; nullopt on the other ranks). Parts that do not merge: the reason
/// is printed and CLI::RuntimeError(2) thrown.
std::optional<MergedResults> results_to_write(const nlohmann::json& part, const std::string& shard_option);

/// Ends a command with rank 0's exit code on every rank (so mpirun's exit status is the run's).
void finish(int code);

/// A progress line on stderr when it is a terminal (trials done, rate, time left); empty otherwise.
std::function<void(std::uint64_t)> progress_line(std::uint64_t total, const std::string& what);

/// Writes `text` to `path` atomically; on failure prints the reason and throws CLI::RuntimeError(2).
void write_text_atomically(const std::string& path, const std::string& text);

/// `json` to `path` (atomically), or to stdout when `path` is empty.
void emit_json(const nlohmann::json& json, const std::string& path);

/// Reads a JSON results file; on failure prints `path: error: ...` and throws CLI::RuntimeError(2).
nlohmann::json read_json_file(const std::string& path);

}  // namespace iinv::sim
