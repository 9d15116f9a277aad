// Pass 3: skills — primitive `uses`, composite bodies, labels, and cyclic definitions.
#include <functional>

#include <fmt/format.h>

#include "elab/passes.hpp"

namespace iinv::elab {

namespace {

void check_cycles(Context& ctx, const std::vector<const ast::SkillDecl*>& decls) {
  const calc::SkillTable& skills = ctx.model.skills;
  enum class Mark { none, active, done };
  std::vector<Mark> mark(skills.size(), Mark::none);
  std::vector<calc::SkillId> stack;
  std::vector<calc::SkillId> to_break;
  std::function<void(calc::SkillId)> visit;
  std::function<void(const calc::Program&)> walk = [&](const calc::Program& p) {
    if (p.op == calc::Program::Op::skill) visit(p.skill);
    for (const auto& conj : p.condition.any_of_all) {
      for (const calc::Predicate& pr : conj) visit(pr.skill);
    }
    for (const calc::Program& c : p.children) walk(c);
  };
  visit = [&](calc::SkillId id) {
    if (mark[id] == Mark::done) return;
    if (mark[id] == Mark::active) {
      std::string chain;
      bool on = false;
      for (calc::SkillId s : stack) {
        if (s == id) on = true;
        if (on) chain += skills[s].name + " -> ";
      }
      chain += skills[id].name;
      ctx.diags.error(decls[id]->name.span, "E0403", "cyclic skill definition: " + chain).help =
          "a composite skill may not use itself, directly or through others";
      // Break the cycle so later passes terminate, once the walk no longer reads this body.
      to_break.push_back(id);
      return;
    }
    mark[id] = Mark::active;
    stack.push_back(id);
    if (skills[id].composite) walk(skills[id].body);
    stack.pop_back();
    mark[id] = Mark::done;
  };
  for (calc::SkillId id = 0; id < skills.size(); ++id) visit(id);
  for (calc::SkillId id : to_break) ctx.model.skills.at(id).body = calc::Program{};
}

void resolve_uses(Context& ctx, const ast::SkillDecl& s, calc::Skill& skill) {
  const calc::ResourceTable& resources = ctx.model.resources;
  for (const ast::CountedName& u : s.uses) {
    auto id = resources.find(u.name.text);
    if (!id) {
      unknown_name(ctx, u.name, DeclKind::resource, "E0401");
      continue;
    }
    if (u.count > 1 && !resources[*id].exclusive) {
      ctx.diags
          .error(u.span, "E0402",
                 fmt::format("'{}' is shared: one instance serves every use on its body, so '{} {}' means nothing",
                             u.name.text, u.count, u.name.text))
          .help = fmt::format("declare distinct resources (e.g. 'front-{0}' and 'rear-{0}') or make '{0}' exclusive",
                              u.name.text);
      continue;
    }
    if (u.count == 0) {
      ctx.diags.error(u.span, "E0404", "a skill uses at least one instance of a resource");
      continue;
    }
    skill.uses[*id] += u.count;
  }
}

bool refers_to_incomplete(const Context& ctx, const calc::Program& p) {
  const calc::SkillTable& skills = ctx.model.skills;
  if (p.op == calc::Program::Op::skill && is_incomplete(ctx, skills[p.skill].name)) return true;
  for (const auto& conj : p.condition.any_of_all) {
    for (const calc::Predicate& pr : conj) {
      if (is_incomplete(ctx, skills[pr.skill].name)) return true;
    }
  }
  for (const calc::Program& c : p.children) {
    if (refers_to_incomplete(ctx, c)) return true;
  }
  return false;
}

// A composite skill built on an incomplete one is incomplete too, in whatever order they are declared.
void propagate_incomplete(Context& ctx) {
  for (bool changed = true; changed;) {
    changed = false;
    for (calc::SkillId id = 0; id < ctx.model.skills.size(); ++id) {
      const calc::Skill& s = ctx.model.skills[id];
      if (!s.composite || is_incomplete(ctx, s.name) || !refers_to_incomplete(ctx, s.body)) continue;
      ctx.incomplete.insert(s.name);
      changed = true;
    }
  }
}

}  // namespace

void elaborate_skills(Context& ctx) {
  std::vector<const ast::SkillDecl*> decls;
  ctx.model.skills.reserve(count_decls<ast::SkillDecl>(ctx));
  for_each_decl<ast::SkillDecl>(ctx, [&](const ast::SkillDecl& s) {
    if (!owns_its_name(ctx, s)) return;
    decls.push_back(&s);
    calc::Skill skill;
    skill.name = s.name.text;
    skill.parameter = s.parameter ? s.parameter->text : "";
    skill.composite = s.composite;
    ctx.model.skill_spans[s.name.text] = s.name.span;
    ctx.model.skills.add(std::move(skill));
  });
  const calc::ResourceTable& resources = ctx.model.resources;
  for (std::size_t i = 0; i < decls.size(); ++i) {
    const ast::SkillDecl& s = *decls[i];
    calc::Skill& skill = ctx.model.skills.at(static_cast<calc::SkillId>(i));
    // A skill that names a broken resource or skill has a demand elab only partly knows.
    const PassedOverWatch watch(ctx);
    if (s.body) {
      skill.body = lower_program(ctx, *s.body);
    } else {
      resolve_uses(ctx, s, skill);
    }
    if (watch.saw_passed_over()) ctx.incomplete.insert(s.name.text);
  }
  // Now skills exist: resolve `realizes`, then close the `provides` relation.
  for_each_decl<ast::ResourceDecl>(ctx, [&](const ast::ResourceDecl& r) {
    if (r.realizes.empty() || !owns_its_name(ctx, r)) return;
    auto rid = resources.find(r.name.text);
    if (!rid || resources[*rid].kind != calc::Kind::mechanics) return;
    auto sid = ctx.model.skills.find(r.realizes.front().text);
    if (!sid) {
      const PassedOverWatch watch(ctx);
      unknown_name(ctx, r.realizes.front(), DeclKind::skill, "E0308");
      if (watch.saw_passed_over()) ctx.incomplete.insert(r.name.text);  // it realizes a broken skill
      return;
    }
    ctx.model.resources.at(*rid).realizes = *sid;
  });
  ctx.model.resources.close();
  check_cycles(ctx, decls);
  propagate_incomplete(ctx);
}

}  // namespace iinv::elab
