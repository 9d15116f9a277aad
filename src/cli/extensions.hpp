#pragma once
/// Subcommand families that live in other modules (`iinv mems ...`, `iinv sim ...`).
#include <CLI/CLI.hpp>

namespace iinv::cli {

void register_extensions(CLI::App& app);

}  // namespace iinv::cli
