#pragma once
/// What every `iinv sim` command shares on the command line: `--shard k/N` (checked when parsed), the
/// terminal progress line, JSON results written atomically (a temporary file renamed into place, so a
/// reader never sees half a result), located errors, and the exit code every rank agrees on.
/// Exit codes: 0 success, 1 a property fails, 2 an input error, 3 inconclusive.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "sim/campaign/campaign.hpp"
#include "sim/runner/trial_pool.hpp"

namespace iinv::cli {

/// --shard k/N, refused at parse time unless 0 <= k < N.
void add_shard_option(CLI::App& command, std::string& shard, const std::string& help);
/// A --shard value that passed the option's check.
sim::Shard requested_shard(const std::string& shard);
/// The trials this process runs (sim::trial_shard); nullopt after printing why.
std::optional<sim::Shard> trial_shard(const std::string& shard);

/// Prints "error: MESSAGE" and gives the exit code of an input error (2).
int input_error(const std::string& message);
/// The spec's diagnostics on stderr (in colour on a terminal).
void print_diagnostics(const sim::LoadedSpec& spec, const diag::Diagnostics& diags);

/// Ends a command with rank 0's exit code on every rank (so mpirun's exit status is the run's).
int finish(int code);

/// A progress line on stderr when it is a terminal (trials done, rate, time left); empty otherwise.
std::function<void(std::uint64_t)> progress_line(std::uint64_t total, const std::string& what);
/// progress_line for every campaign a command runs.
sim::ProgressFactory progress_lines();

/// `text` to `path` atomically; false after printing why.
bool write_text_atomically(const std::string& path, const std::string& text);
/// `json` to `path` (atomically), or to stdout when `path` is empty; false after printing why.
bool emit_json(const nlohmann::json& json, const std::string& path);
/// A JSON results file; nullopt after printing `path: error: ...`.
std::optional<nlohmann::json> read_json_file(const std::string& path);

/// `iinv sim`'s subcommands, each registered on `sim_app` like the top-level ones.
Action register_sim_arc(CLI::App& sim_app, CommonOptions& o);
Action register_sim_scurve(CLI::App& sim_app, CommonOptions& o);
Action register_sim_merge(CLI::App& sim_app, CommonOptions& o);
Action register_sim_run(CLI::App& sim_app, CommonOptions& o);
Action register_sim_equiv(CLI::App& sim_app, CommonOptions& o);
Action register_sim_check(CLI::App& sim_app, CommonOptions& o);
Action register_sim_swap(CLI::App& sim_app, CommonOptions& o);
Action register_sim_push(CLI::App& sim_app, CommonOptions& o);

}  // namespace iinv::cli
