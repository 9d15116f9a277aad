#pragma once
/// `iinv mems equilibria|plan|simulate|sort`: registration on the lead's CLI11 app.
///
/// Exit convention: each subcommand's callback throws CLI::RuntimeError(code) when code != 0 (CLI11's
/// app.exit() then returns it): 0 success, 1 a property fails (no plan exists, no sorting program, the array run
/// disagrees), 2 input errors (printed to stderr as "file: message"), 3 unknown or budget exceeded.
/// Output: --format text|json to stdout; -o PATH writes a picture (.svg or .png).

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace iinv::mems {

/// Looks up a part declared in spec files by name; returns its vertices in metres or nullopt with `error` set.
using MemsPartLookup =
    std::function<std::optional<std::vector<Eigen::Vector2d>>(const std::string& part_name, std::string& error)>;

/// Adds the subcommands `equilibria`, `plan`, `simulate` and `sort` to `mems_app`.
void register_mems_commands(CLI::App& mems_app, MemsPartLookup lookup);

}  // namespace iinv::mems
