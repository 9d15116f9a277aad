#pragma once
/// Skills and programs (docs/language.md §4) in the calculus' own terms: ids instead of spans.
#include <string>
#include <vector>

#include "calculus/resources.hpp"

namespace iinv::calc {

/// One predicate of a condition, possibly negated.
struct Predicate {
  bool negated = false;
  SkillId skill = 0;
};

/// A disjunction of conjunctions of predicates.
struct Condition {
  std::vector<std::vector<Predicate>> any_of_all;
};

/// A skill expression. skill: `skill`, `label`; sequence/parallel: children; until: {body} + condition;
/// repeat: {body}; if_then_else: {then} or {then, else} + condition.
struct Program {
  enum class Op { skill, skip, sequence, parallel, until, repeat, if_then_else };
  Op op = Op::skip;
  SkillId skill = 0;
  std::string label;
  std::vector<Program> children;
  Condition condition;
};

struct Skill {
  std::string name;
  std::string parameter;  // `goto(position)`: "position"; empty when none
  bool composite = false;
  ResourceCounts uses;  // primitive skills
  Program body;         // composite skills
};

/// All skills of a program; composite bodies refer to skills by id.
class SkillTable {
 public:
  SkillId add(Skill s);
  void reserve(std::size_t n) { skills_.reserve(n); }
  std::size_t size() const { return skills_.size(); }
  const Skill& operator[](SkillId id) const { return skills_.at(id); }
  Skill& at(SkillId id) { return skills_.at(id); }
  std::optional<SkillId> find(const std::string& name) const;
  const std::vector<Skill>& all() const { return skills_; }

 private:
  std::vector<Skill> skills_;
  std::map<std::string, SkillId> by_name_;
};

/// Renders a program in the spec syntax, with the fewest parentheses that keep its meaning.
std::string format_program(const SkillTable& skills, const Program& p);

}  // namespace iinv::calc
