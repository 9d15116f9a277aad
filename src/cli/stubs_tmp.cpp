#include "cli/commands.hpp"
namespace iinv::cli {
Action register_prove(CLI::App& app, CommonOptions&) { app.add_subcommand("prove"); return [] { return 0; }; }
Action register_reduce(CLI::App& app, CommonOptions&) { app.add_subcommand("reduce"); return [] { return 0; }; }
Action register_signature(CLI::App& app, CommonOptions&) { app.add_subcommand("signature"); return [] { return 0; }; }
Action register_table(CLI::App& app, CommonOptions&) { app.add_subcommand("table"); return [] { return 0; }; }
Action register_lattice(CLI::App& app, CommonOptions&) { app.add_subcommand("lattice"); return [] { return 0; }; }
Action register_verify(CLI::App& app, CommonOptions&) { app.add_subcommand("verify"); return [] { return 0; }; }
}
