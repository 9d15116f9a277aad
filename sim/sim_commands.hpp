#pragma once
/// The `iinv sim` subcommands (run, equiv, arc, scurve, merge), for the lead's CLI11 application:
///   CLI::App app; auto* sim = app.add_subcommand("sim", "..."); iinv::sim::register_sim_commands(*sim);
/// Each writes JSON to -o (stdout without), prints a progress line only on a terminal, runs -j N threads
/// and --shard k/N of the trials, and signals its outcome by throwing CLI::RuntimeError(code): 1 a
/// property fails, 2 an input error, 3 inconclusive (0: returns normally).
#include <CLI/CLI.hpp>

namespace iinv::sim {

void register_sim_commands(CLI::App& sim_app);

}  // namespace iinv::sim
