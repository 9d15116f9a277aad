#include "test_support.hpp"

#include <sstream>

#include "grammar/parse.hpp"

namespace iinv::grammar::testing {

std::string parsed::text(diag::Span span) const {
  return sources.file(span.file).text().substr(span.begin, span.end - span.begin);
}

std::string parsed::messages() const {
  std::ostringstream out;
  for (const auto& d : diags.items()) {
    const auto lc = sources.file(d.span.file).line_column(d.span.begin);
    out << lc.line << ":" << lc.column << ": " << d.message << " [" << d.code << "]\n";
  }
  return out.str();
}

std::unique_ptr<parsed> parse_text(std::string text, std::string name) {
  auto p = std::make_unique<parsed>();
  p->id = p->sources.add(std::move(name), std::move(text));
  p->file = grammar::parse(p->sources, p->id, p->diags);
  return p;
}

namespace {
std::string show_condition(const ast::Condition& c) {
  std::string out = "[";
  for (std::size_t i = 0; i < c.any_of_all.size(); ++i) {
    if (i) out += " | ";
    for (std::size_t j = 0; j < c.any_of_all[i].size(); ++j) {
      if (j) out += " & ";
      if (c.any_of_all[i][j].negated) out += "!";
      out += c.any_of_all[i][j].predicate.text;
    }
  }
  return out + "]";
}

std::string show_children(const ast::Expr& e) {
  std::string out;
  for (std::size_t i = 0; i < e.children.size(); ++i) out += (i ? ", " : "") + show(e.children[i]);
  return out;
}
}  // namespace

std::string show(const ast::Expr& e) {
  switch (e.kind) {
    case ast::ExprKind::skill: return e.name.text + (e.label ? "(" + e.label->text + ")" : "");
    case ast::ExprKind::skip: return "skip";
    case ast::ExprKind::sequence: return "seq(" + show_children(e) + ")";
    case ast::ExprKind::parallel: return "par(" + show_children(e) + ")";
    case ast::ExprKind::until:
      return "until(" + show_children(e) + "; " + (e.condition ? show_condition(*e.condition) : "?") + ")";
    case ast::ExprKind::repeat: return "repeat(" + show_children(e) + ")";
    case ast::ExprKind::if_then_else: {
      std::string out = "if(" + (e.condition ? show_condition(*e.condition) : "?");
      for (const auto& c : e.children) out += "; " + show(c);
      return out + ")";
    }
  }
  return "?";
}

std::string program(const std::string& text) {
  auto p = parse_text("skill x = " + text + ";");
  if (p->diags.has_errors() || p->file.declarations.size() != 1 || !p->file.declarations.get_if<ast::SkillDecl>(0)) {
    return "error: " + p->messages();
  }
  return show(*p->file.declarations.get_if<ast::SkillDecl>(0)->body);
}

}  // namespace iinv::grammar::testing
