#pragma once
/// `iinv sim run`, `iinv sim equiv` and `iinv sim check`: simulations driven by spec files.
#include <CLI/CLI.hpp>

namespace iinv::sim {

void register_spec_commands(CLI::App& sim_app);

}  // namespace iinv::sim
