#pragma once
/// `iinv sim swap -f SPEC PROTOCOL`: role swapping (back-and-fill) runs of a two-agent spec protocol.
#include <CLI/CLI.hpp>

namespace iinv::sim {

void register_swap_command(CLI::App& sim_app);

}  // namespace iinv::sim
