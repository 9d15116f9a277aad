#pragma once
/// Skill expressions (docs/language.md §4) as a tree with spans.
#include <vector>

#include "ast/boxed.hpp"
#include "ast/names.hpp"

namespace iinv::ast {

/// `[not] NAME`, one predicate of a condition.
struct ConditionTerm {
  bool negated = false;
  Name predicate;
};

/// `p and q or not r`: a disjunction of conjunctions (`and` binds tighter).
struct Condition {
  std::vector<std::vector<ConditionTerm>> any_of_all;
  Span span;
};

enum class ExprKind { skill, skip, sequence, parallel, until, repeat, if_then_else };

/// One node of a skill expression.
/// skill: `name` and optional `label`; sequence/parallel: `children` (two or more);
/// until: children = {body}, `condition`; repeat: children = {body};
/// if_then_else: children = {then} or {then, else}, `condition`.
/// The label and the condition are boxed: few nodes have them (see Boxed).
struct Expr {
  ExprKind kind = ExprKind::skip;
  Span span;
  Name name;
  Boxed<Name> label;
  std::vector<Expr> children;
  Boxed<Condition> condition;
};

}  // namespace iinv::ast
