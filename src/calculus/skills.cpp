#include "calculus/skills.hpp"

namespace iinv::calc {

SkillId SkillTable::add(Skill s) {
  const auto id = static_cast<SkillId>(skills_.size());
  by_name_.emplace(s.name, id);
  skills_.push_back(std::move(s));
  return id;
}

std::optional<SkillId> SkillTable::find(const std::string& name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

namespace {

// Binding strength, loosest first, as in docs/language.md §4.
int precedence(Program::Op op) {
  switch (op) {
    case Program::Op::sequence: return 0;
    case Program::Op::parallel: return 1;
    case Program::Op::until: return 2;
    case Program::Op::repeat:
    case Program::Op::if_then_else: return 3;
    case Program::Op::skill:
    case Program::Op::skip: return 4;
  }
  return 4;
}

std::string format_condition(const SkillTable& skills, const Condition& c) {
  std::string out;
  for (std::size_t i = 0; i < c.any_of_all.size(); ++i) {
    if (i > 0) out += " or ";
    for (std::size_t j = 0; j < c.any_of_all[i].size(); ++j) {
      if (j > 0) out += " and ";
      if (c.any_of_all[i][j].negated) out += "not ";
      out += skills[c.any_of_all[i][j].skill].name;
    }
  }
  return out;
}

std::string format_at(const SkillTable& skills, const Program& p, int context);

std::string wrap(const SkillTable& skills, const Program& p, int context) {
  std::string inner = format_at(skills, p, precedence(p.op));
  return precedence(p.op) < context ? "(" + inner + ")" : inner;
}

std::string format_at(const SkillTable& skills, const Program& p, int /*context*/) {
  switch (p.op) {
    case Program::Op::skip: return "skip";
    case Program::Op::skill: return p.label.empty() ? skills[p.skill].name : skills[p.skill].name + "(" + p.label + ")";
    case Program::Op::sequence:
    case Program::Op::parallel: {
      const bool seq = p.op == Program::Op::sequence;
      std::string out;
      for (std::size_t i = 0; i < p.children.size(); ++i) {
        if (i > 0) out += seq ? " ; " : " | ";
        out += wrap(skills, p.children[i], precedence(p.op) + 1);
      }
      return out;
    }
    case Program::Op::until:
      return wrap(skills, p.children.at(0), 3) + " until " + format_condition(skills, p.condition);
    case Program::Op::repeat: return "repeat " + wrap(skills, p.children.at(0), 3);
    case Program::Op::if_then_else: {
      // A then-branch that is itself an if without else would capture our else: parenthesise it.
      const Program& then_branch = p.children.at(0);
      std::string then_text = wrap(skills, then_branch, 3);
      if (p.children.size() > 1 && then_branch.op == Program::Op::if_then_else) then_text = "(" + then_text + ")";
      std::string out = "if " + format_condition(skills, p.condition) + " then " + then_text;
      if (p.children.size() > 1) out += " else " + wrap(skills, p.children[1], 3);
      return out;
    }
  }
  return {};
}

}  // namespace

std::string format_program(const SkillTable& skills, const Program& p) { return format_at(skills, p, 0); }

}  // namespace iinv::calc
