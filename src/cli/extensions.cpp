#include "cli/extensions.hpp"

#include <filesystem>
#include <memory>

#include "cli/common.hpp"
#include "mems/mems_commands.hpp"
#ifdef IINV_HAVE_SIM
#include "sim/sim_commands.hpp"
#endif

namespace iinv::cli {

namespace {

// `part NAME { polygon ... }` from the spec files named with -f (or the *.iinv files here), in metres.
std::optional<std::vector<Eigen::Vector2d>> find_part(const std::vector<std::string>& files, const std::string& name,
                                                      std::string& error) {
  CommonOptions o;
  o.spec_files = files;
  const auto inputs = spec_inputs(o);
  if (inputs.empty()) {
    error = "no spec files to look up part '" + name + "' in: pass -f FILE.iinv (before the subcommand)";
    return std::nullopt;
  }
  driver::CheckedProgram p = load_merged(o);
  if (p.input_errors()) {
    error = "the spec files have errors (printed above)";
    return std::nullopt;
  }
  const elab::Part* part = p.model.part(name);
  if (!part) {
    error = "no part named '" + name + "' in " + std::to_string(inputs.size()) + " spec file(s)";
    return std::nullopt;
  }
  std::vector<Eigen::Vector2d> polygon;
  for (const auto& [x, y] : part->polygon) polygon.emplace_back(x, y);
  return polygon;
}

}  // namespace

void register_extensions(CLI::App& app) {
  CLI::App* mems =
      app.add_subcommand("mems", "MEMS actuator arrays: squeeze equilibria, orienting plans, array runs, sorting");
  auto files = std::make_shared<std::vector<std::string>>();
  mems->add_option("-f,--file", *files, "Spec files that declare parts (repeatable; give before the subcommand)")
      ->allow_extra_args(false);
  mems->require_subcommand(1);
  iinv::mems::register_mems_commands(
      *mems, [files](const std::string& name, std::string& error) { return find_part(*files, name, error); });
#ifdef IINV_HAVE_SIM
  CLI::App* sim =
      app.add_subcommand("sim", "The Bullet simulator: protocols on simulated robots, equivalence by simulation");
  sim->require_subcommand(1);
  iinv::sim::register_sim_commands(*sim);
#endif
}

}  // namespace iinv::cli
