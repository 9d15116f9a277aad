// `iinv mems ...`: the MEMS planners' family, with the parts of the spec files named by its own -f.
#include <memory>

#include "cli/common.hpp"
#include "cli/mems/part_options.hpp"
#include "cli/subcommands.hpp"
#include "diag/edit_distance.hpp"

namespace iinv::cli {

namespace {

// `part NAME { polygon ... }` from the spec files named with -f (or the *.iinv files here), in metres.
std::optional<std::vector<Eigen::Vector2d>> find_part(const CommonOptions& o, const std::string& name,
                                                      std::string& error) {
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
    std::vector<std::string> names;
    for (const elab::Part& declared : p.model.parts) names.push_back(declared.name);
    if (auto guess = diag::closest_name(name, names)) error += "; did you mean '" + *guess + "'?";
    return std::nullopt;
  }
  std::vector<Eigen::Vector2d> polygon;
  for (const auto& [x, y] : part->polygon) polygon.emplace_back(x, y);
  return polygon;
}

}  // namespace

Action register_mems_commands(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup) {
  mems_app.require_subcommand(1);
  auto members = std::make_shared<Subcommands>();
  members->add(mems_app, register_mems_equilibria(mems_app, o, lookup));
  members->add(mems_app, register_mems_plan(mems_app, o, lookup));
  members->add(mems_app, register_mems_simulate(mems_app, o, lookup));
  members->add(mems_app, register_mems_sort(mems_app, o, lookup));
  return [members] { return members->run(); };
}

Action register_mems(CLI::App& app, CommonOptions& o) {
  CLI::App* mems =
      app.add_subcommand("mems", "MEMS actuator arrays: squeeze equilibria, orienting plans, array runs, sorting");
  mems->add_option("-f,--file", o.spec_files, "Spec files that declare parts (repeatable; give before the subcommand)")
      ->allow_extra_args(false);
  return register_mems_commands(
      *mems, o, [&o](const std::string& name, std::string& error) { return find_part(o, name, error); });
}

}  // namespace iinv::cli
