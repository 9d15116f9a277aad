// iinv: information invariants for distributed robot manipulation. A thin main over the library.
#include <iostream>

#include "cli/commands.hpp"
#include "cli/subcommands.hpp"

#ifndef IINV_VERSION
#define IINV_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App app{"iinv: compare robot protocols by the resources they need (information invariants)"};
  app.set_version_flag("--version", std::string("iinv ") + IINV_VERSION);
  app.require_subcommand(1);
  iinv::cli::CommonOptions options;
  iinv::cli::Subcommands commands;
  for (auto reg :
       {iinv::cli::register_check, iinv::cli::register_prove, iinv::cli::register_reduce, iinv::cli::register_signature,
        iinv::cli::register_table, iinv::cli::register_lattice, iinv::cli::register_verify, iinv::cli::register_design,
        iinv::cli::register_explain, iinv::cli::register_fmt, iinv::cli::register_lsp, iinv::cli::register_mems,
        iinv::cli::register_sim, iinv::cli::register_man, iinv::cli::register_completion}) {
    commands.add(app, reg(app, options));
  }
  if (const auto unknown = iinv::cli::unknown_subcommand(app, argc, argv)) {
    std::cerr << *unknown;
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // Usage errors are input errors (exit 2); --help and --version succeed.
    return code == 0 ? 0 : 2;
  }
  try {
    return commands.run();
  } catch (const std::exception& e) {
    std::cerr << "iinv: internal error: " << e.what() << "\n";
    return 70;
  }
}
