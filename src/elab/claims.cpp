// Pass 6: claims — sides that exist, additions only with `<=`, additions that are resources.
#include <fmt/format.h>

#include "diag/edit_distance.hpp"
#include "elab/passes.hpp"
#include "scenario/scenario_entries.hpp"

namespace iinv::elab {

namespace {

bool side_exists(Context& ctx, const ast::Name& n) {
  if (ctx.model.protocol(n.text) || ctx.model.skills.find(n.text)) return true;
  auto it = ctx.names.find(n.text);
  if (it != ctx.names.end() && (it->second.kind == DeclKind::skill || it->second.kind == DeclKind::protocol)) {
    // Declared as a side can be but not elaborated (broken, or a re-binding that failed with its own error).
    note_passed_over(ctx);
    return false;
  }
  if (it != ctx.names.end()) {
    diag::Diagnostic& d = ctx.diags.error(
        n.span, "E0601",
        fmt::format("'{}' is a {}; a claim compares skills or protocols", n.text, decl_kind_name(it->second.kind)));
    d.notes.push_back({it->second.span, "declared here"});
    return false;
  }
  std::vector<std::string> candidates = names_of(ctx, DeclKind::skill);
  for (const std::string& p : names_of(ctx, DeclKind::protocol)) candidates.push_back(p);
  diag::Diagnostic& d = ctx.diags.error(n.span, "E0602", fmt::format("unknown protocol or skill '{}'", n.text));
  if (auto s = diag::closest_name(n.text, candidates)) d.message += fmt::format("; did you mean '{}'?", *s);
  d.help = "a claim's sides are skills or protocols declared in this file or its imports";
  return false;
}

std::string claim_text(const ast::ClaimDecl& c) {
  std::string out = c.negated ? "not " : "";
  out +=
      c.lhs.text + " " + calc::relation_symbol(c.relation) + (c.bits ? std::to_string(*c.bits) : "") + " " + c.rhs.text;
  for (std::size_t i = 0; i < c.additions.size(); ++i) {
    out += i == 0 ? " + " : ", ";
    if (c.additions[i].count_written) out += std::to_string(c.additions[i].count) + " ";
    out += c.additions[i].name.text;
  }
  if (c.minimal) out += " minimal";
  return out;
}

}  // namespace

void elaborate_claims(Context& ctx) {
  ctx.model.claims.reserve(count_decls<ast::ClaimDecl>(ctx));
  for_each_decl<ast::ClaimDecl>(ctx, [&](const ast::ClaimDecl& c) {
    bool ok = side_exists(ctx, c.lhs);
    ok = side_exists(ctx, c.rhs) && ok;
    if (c.by_simulation) {
      const ast::Name& scenario_name = *c.scenario;
      if (!ctx.model.scenario(scenario_name.text) && ctx.names.count(scenario_name.text) == 0) {
        bool declared = false;
        for_each_decl<ast::ScenarioDecl>(
            ctx, [&](const ast::ScenarioDecl& s) { declared = declared || s.name.text == scenario_name.text; });
        if (!declared) unknown_name(ctx, scenario_name, DeclKind::scenario, "E0603");
      }
      // The overrides are read on top of the scenario's entries, as the simulator will apply them.
      const Scenario* scenario = ctx.model.scenario(scenario_name.text);
      sim::ScenarioOverrides overrides;
      ok = sim::lower_scenario_entries(c.overrides, ctx.diags, overrides, scenario ? &scenario->settings : nullptr) &&
           ok;
      if (ok)
        ctx.model.simulation_claims.push_back({fmt::format("{}{} ~ {} by simulation {}", c.negated ? "not " : "",
                                                           c.lhs.text, c.rhs.text, scenario_name.text),
                                               c.negated, c.lhs.text, c.rhs.text, scenario_name.text,
                                               std::move(overrides), c.span});
      return;
    }
    if (c.relation != calc::Relation::reduces && !c.additions.empty()) {
      ctx.diags
          .error(c.additions_span, "E0604",
                 fmt::format("additions go with '<=' only; '{}' compares the two sides with nothing added",
                             calc::relation_symbol(c.relation)))
          .help = "write the reduction in one direction: `claim A <= B + R;`";
      ok = false;
    }
    if (c.relation != calc::Relation::reduces && c.minimal) {
      ctx.diags.error(c.minimal_span, "E0605", "'minimal' goes with '<=' and its additions only").help =
          "`minimal` says the additions of a `<=` claim are a least addition";
      ok = false;
    }
    Claim claim;
    claim.text = claim_text(c);
    claim.negated = c.negated;
    claim.relation = c.relation;
    claim.bits = c.bits;
    claim.lhs = c.lhs.text;
    claim.rhs = c.rhs.text;
    claim.minimal = c.minimal;
    claim.span = c.span;
    for (const ast::CountedName& a : c.additions) {
      auto id = ctx.model.resources.find(a.name.text);
      if (!id) {
        unknown_name(ctx, a.name, DeclKind::resource, "E0606");
        ok = false;
        continue;
      }
      // Mechanics in an addition are free and ignored (docs/language.md §5).
      if (ctx.model.resources[*id].kind != calc::Kind::mechanics && a.count > 0) claim.additions[*id] += a.count;
    }
    if (ok) ctx.model.claims.push_back(std::move(claim));
  });
}

}  // namespace iinv::elab
