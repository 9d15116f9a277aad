#include "elab/elaborate.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "elab/passes.hpp"

namespace iinv::elab {

namespace {

Model run_passes(const LoadedProgram& program, diag::Diagnostics& diags, bool release_items) {
  Context ctx{program, diags, {}, {}, 0, {}, {}, {}, release_items};
  // The passes, in dependency order: each reads what the previous ones built.
  collect_names(ctx);
  elaborate_resources(ctx);
  elaborate_skills(ctx);
  elaborate_robots(ctx);
  elaborate_protocols(ctx);
  elaborate_parts_and_scenarios(ctx);
  elaborate_claims(ctx);
  elaborate_catalogues_and_designs(ctx);
  return std::move(ctx.model);
}

}  // namespace

Model elaborate(const LoadedProgram& program, diag::Diagnostics& diags) { return run_passes(program, diags, false); }

Model elaborate_releasing(LoadedProgram& program, diag::Diagnostics& diags) {
  const bool alone = program.trees_are_the_loaders && std::all_of(program.files.begin(), program.files.end(),
                                                                  [](const auto& f) { return f.use_count() == 1; });
  return run_passes(program, diags, alone);
}

}  // namespace iinv::elab
