#pragma once
/// How a campaign's trials are split between processes: `--shard k/N` as given, or the ranks of mpirun; and
/// what a process writes afterwards (its shard alone, or on rank 0 every rank's results merged).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/campaign/results_merge.hpp"
#include "sim/runner/trial_pool.hpp"

namespace iinv::sim {

/// Parses "k/N" with 0 <= k < N; nullopt otherwise.
std::optional<Shard> parse_shard(const std::string& text);

/// The trials this process runs: `requested` (--shard k/N), or under mpirun rank k of N. Both splits at
/// once: nullopt with `error` set.
std::optional<Shard> trial_shard(const Shard& requested, std::string& error);

/// What a command writes: its own results when they are one shard of a --shard split, otherwise the whole
/// run's (under mpirun, merged on rank 0; nullopt on the other ranks). Parts that do not merge: the
/// result's `error` says why.
std::optional<MergedResults> results_to_write(const nlohmann::json& part, const Shard& requested);

}  // namespace iinv::sim
