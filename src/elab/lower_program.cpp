// Lowering skill expressions: names resolved to skills, labels checked against parameters.
#include <fmt/format.h>

#include "elab/passes.hpp"

namespace iinv::elab {

namespace {

constexpr int max_depth = 512;

std::optional<calc::SkillId> resolve(Context& ctx, const ast::Name& name) {
  auto id = ctx.model.skills.find(name.text);
  if (!id) unknown_name(ctx, name, DeclKind::skill, "E0410");
  // A skill whose own body lost a broken part: counted like a broken name, so that what runs this
  // program is not checked against a demand that is only partly known.
  if (id && is_incomplete(ctx, name.text)) note_passed_over(ctx);
  return id;
}

calc::Condition lower_condition(Context& ctx, const ast::Condition& c, bool& ok) {
  calc::Condition out;
  for (const auto& conj : c.any_of_all) {
    std::vector<calc::Predicate> all;
    for (const ast::ConditionTerm& t : conj) {
      auto id = resolve(ctx, t.predicate);
      if (!id) {
        ok = false;
        continue;
      }
      all.push_back({t.negated, *id});
    }
    if (!all.empty()) out.any_of_all.push_back(std::move(all));
  }
  if (out.any_of_all.empty()) ok = false;
  return out;
}

calc::Program lower(Context& ctx, const ast::Expr& e, int depth) {
  using Op = calc::Program::Op;
  calc::Program p;
  if (depth > max_depth) {
    ctx.diags.error(e.span, "E0412", "program nested too deeply");
    return p;
  }
  switch (e.kind) {
    case ast::ExprKind::skip: return p;
    case ast::ExprKind::skill: {
      auto id = resolve(ctx, e.name);
      if (!id) return p;
      p.op = Op::skill;
      p.skill = *id;
      if (e.label) {
        if (ctx.model.skills[*id].parameter.empty()) {
          ctx.diags.error(e.label->span, "E0411", fmt::format("skill '{}' takes no label", e.name.text)).help =
              fmt::format("declare it as `skill {}(PARAMETER) uses ...;` or drop the label", e.name.text);
        }
        p.label = e.label->text;
      }
      return p;
    }
    case ast::ExprKind::sequence: p.op = Op::sequence; break;
    case ast::ExprKind::parallel: p.op = Op::parallel; break;
    case ast::ExprKind::until: p.op = Op::until; break;
    case ast::ExprKind::repeat: p.op = Op::repeat; break;
    case ast::ExprKind::if_then_else: p.op = Op::if_then_else; break;
  }
  for (const ast::Expr& c : e.children) p.children.push_back(lower(ctx, c, depth + 1));
  if (p.op == Op::until || p.op == Op::if_then_else) {
    bool ok = static_cast<bool>(e.condition);  // always set by the grammar for these kinds
    if (e.condition) p.condition = lower_condition(ctx, *e.condition, ok);
    if (!ok && p.condition.any_of_all.empty()) {
      // An unresolved condition: keep the body so demands of the rest still make sense.
      return p.children.empty() ? calc::Program{} : p.children.front();
    }
  }
  if (p.children.empty()) return calc::Program{};
  return p;
}

}  // namespace

calc::Program lower_program(Context& ctx, const ast::Expr& e) { return lower(ctx, e, 0); }

}  // namespace iinv::elab
