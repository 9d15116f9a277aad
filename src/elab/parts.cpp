// Pass 7: parts (polygons for the planners) and scenarios (kept as written; the simulator checks keys).
#include <fmt/format.h>

#include "elab/passes.hpp"
#include "mems/polygon.hpp"
#include "scenario/scenario_entries.hpp"

namespace iinv::elab {

void elaborate_parts_and_scenarios(Context& ctx) {
  for_each_decl<ast::PartDecl>(ctx, [&](const ast::PartDecl& p) {
    if (!owns_its_name(ctx, p)) return;
    Part part{p.name.text, {}, p.name.span};
    bool ok = true;
    for (const ast::Point& pt : p.polygon) {
      for (const ast::Quantity* q : {&pt.x, &pt.y}) {
        if (!q->unit.empty() && q->unit != "mm" && q->unit != "cm" && q->unit != "m" && q->unit != "um") {
          ctx.diags
              .error(q->span, "E0701", fmt::format("a polygon vertex is a length; '{}' is not a length unit", q->unit))
              .help = "use um, mm, cm or m";
          ok = false;
        }
      }
      part.polygon.emplace_back(pt.x.value, pt.y.value);
    }
    if (part.polygon.size() < 3) {
      ctx.diags.error(p.name.span, "E0702",
                      fmt::format("part '{}' needs a polygon of at least 3 vertices", p.name.text));
      ok = false;
    }
    if (ok) {
      // The planners' own validation, reported here so that the error points at the declaration.
      std::vector<iinv::mems::Point> vertices;
      for (const auto& [x, y] : part.polygon) vertices.emplace_back(x, y);
      const auto checked = iinv::mems::validate_polygon(vertices);
      if (!checked.polygon) {
        ctx.diags.error(p.name.span, "E0703", fmt::format("part '{}': {}", p.name.text, checked.error)).help =
            "list the vertices once each, in order around the outline (docs/mems.md, \"Model and units\")";
        ok = false;
      }
    }
    if (ok) ctx.model.parts.push_back(std::move(part));
  });
  for_each_decl<ast::ScenarioDecl>(ctx, [&](const ast::ScenarioDecl& s) {
    if (!owns_its_name(ctx, s)) return;
    Scenario scenario{s.name.text, {}, s.name.span};
    sim::lower_scenario_entries(s.entries, ctx.diags, scenario.settings);
    ctx.model.scenarios.push_back(std::move(scenario));
  });
}

}  // namespace iinv::elab
