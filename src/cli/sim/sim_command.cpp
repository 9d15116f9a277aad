// `iinv sim ...`: the simulator's family of commands (a build with the simulator; sim_absent.cpp otherwise).
#include <memory>

#include "cli/sim/sim_io.hpp"
#include "cli/subcommands.hpp"

namespace iinv::cli {

Action register_sim(CLI::App& app, CommonOptions& o) {
  CLI::App* sim =
      app.add_subcommand("sim", "The Bullet simulator: protocols on simulated robots, equivalence by simulation");
  sim->require_subcommand(1);
  auto members = std::make_shared<Subcommands>();
  for (auto reg : {register_sim_arc, register_sim_scurve, register_sim_merge, register_sim_run, register_sim_equiv,
                   register_sim_check, register_sim_swap, register_sim_push}) {
    members->add(*sim, reg(*sim, o));
  }
  return [members] { return members->run(); };
}

}  // namespace iinv::cli
