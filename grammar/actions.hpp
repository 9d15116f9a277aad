#pragma once
/// Semantic actions that fill the public AST from the rules: member setters and the expression builders
/// (n-ary flattening of `;` and `|`, wrapping for `until`, `repeat`, `if`).
#include <boost/spirit/home/x3.hpp>
#include <utility>

#include "ast/program.hpp"

namespace iinv::grammar::actions {

namespace x3 = boost::spirit::x3;

/// `_val.*member = _attr`.
template <typename T, typename M>
constexpr auto assign(M T::*member) {
  return [member](auto& ctx) { x3::_val(ctx).*member = std::move(x3::_attr(ctx)); };
}

/// `(_val.*member).push_back(_attr)`.
template <typename T, typename M>
constexpr auto append(M T::*member) {
  return [member](auto& ctx) { (x3::_val(ctx).*member).push_back(std::move(x3::_attr(ctx))); };
}

/// `(_val.*member).push_back({number, span})` for attributes kept with the place they were written.
template <typename T, typename M>
constexpr auto append_number(M T::*member) {
  return [member](auto& ctx) { (x3::_val(ctx).*member).emplace_back(x3::_attr(ctx).value, x3::_attr(ctx).span); };
}

inline constexpr auto set_val = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };
inline constexpr auto push_val = [](auto& ctx) { x3::_val(ctx).push_back(std::move(x3::_attr(ctx))); };

/// `_val ; _attr` (or `|`): one n-ary node, splicing operands of the same kind (also parenthesised ones,
/// since both operators are associative), so `a ; (b ; c) ; d` is one four-step sequence.
template <ast::ExprKind Kind>
struct extend_nary {
  template <typename Context>
  void operator()(Context& ctx) const {
    ast::Expr& val = x3::_val(ctx);
    ast::Expr& item = x3::_attr(ctx);
    if (val.kind != Kind) {
      ast::Expr node;
      node.kind = Kind;
      node.span = val.span;
      node.children.push_back(std::move(val));
      val = std::move(node);
    }
    val.span.end = item.span.end;
    if (item.kind == Kind) {
      for (auto& child : item.children) val.children.push_back(std::move(child));
    } else {
      val.children.push_back(std::move(item));
    }
  }
};

/// `_val until _attr`.
inline constexpr auto wrap_until = [](auto& ctx) {
  ast::Expr& val = x3::_val(ctx);
  ast::Expr node;
  node.kind = ast::ExprKind::until;
  node.span = val.span;
  node.children.push_back(std::move(val));
  node.condition = std::move(x3::_attr(ctx));
  val = std::move(node);
};

inline constexpr auto make_repeat = [](auto& ctx) {
  x3::_val(ctx).kind = ast::ExprKind::repeat;
  x3::_val(ctx).children.push_back(std::move(x3::_attr(ctx)));
};

inline constexpr auto start_if = [](auto& ctx) {
  x3::_val(ctx).kind = ast::ExprKind::if_then_else;
  x3::_val(ctx).condition = std::move(x3::_attr(ctx));
};

inline constexpr auto push_child = [](auto& ctx) { x3::_val(ctx).children.push_back(std::move(x3::_attr(ctx))); };

inline constexpr auto make_skill = [](auto& ctx) {
  x3::_val(ctx).kind = ast::ExprKind::skill;
  x3::_val(ctx).name = std::move(x3::_attr(ctx));
};

inline constexpr auto make_skip = [](auto& ctx) { x3::_val(ctx).kind = ast::ExprKind::skip; };

}  // namespace iinv::grammar::actions
