#include "elab/elaborate.hpp"

#include <fmt/format.h>

#include "elab/passes.hpp"

namespace iinv::elab {

Model elaborate(const LoadedProgram& program, diag::Diagnostics& diags) {
  Context ctx{program, diags, {}, {}, 0, {}, {}, {}};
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

}  // namespace iinv::elab
