// `iinv lsp`: the language server over stdin and stdout (docs/editors.md).
#include <csignal>
#include <iostream>

#include "cli/commands.hpp"
#include "lsp/server.hpp"

#ifdef IINV_HAVE_SIM
#include "scenario/scenario.hpp"
#endif

namespace iinv::cli {

Action register_lsp(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd = app.add_subcommand("lsp", "Serve the Language Server Protocol on stdin/stdout (for editors)");
  cmd->add_option("--budget", o.budget, "Search nodes per claim for code lenses")->capture_default_str();
  return [&o] {
    // A client that exits closes our stdout: writes must fail (and we stop at the end of stdin), not kill us.
    std::signal(SIGPIPE, SIG_IGN);
    std::ios::sync_with_stdio(false);
    lsp::ServerOptions options;
    options.prover.budget = o.budget;
#ifdef IINV_HAVE_SIM
    for (const sim::ScenarioKeyInfo& k : sim::scenario_keys())
      options.scenario_keys.push_back({k.key, k.unit, k.meaning});
#endif
    lsp::Server server(std::cin, std::cout, std::move(options));
    return server.run();
  };
}

}  // namespace iinv::cli
