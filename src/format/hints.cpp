#include "format/hints.hpp"

#include <algorithm>

namespace iinv::format {

namespace {

bool inside(const std::vector<diag::Span>& spans, std::uint32_t offset) {
  return std::any_of(spans.begin(), spans.end(),
                     [offset](const diag::Span& s) { return s.begin <= offset && offset < s.end; });
}

struct Collector {
  Hints& hints;

  void operator()(const ast::SkillDecl& s) const {
    if (s.body) hints.expressions.push_back(s.body->span);
    if (s.parameter) hints.parameterised_names.push_back(s.name.span.begin);
  }
  void operator()(const ast::ProtocolDecl& p) const {
    for (const ast::ProtocolItem& item : p.items) {
      if (const auto* agent = std::get_if<ast::AgentItem>(&item)) hints.expressions.push_back(agent->program.span);
    }
  }
  void operator()(const ast::ClaimDecl& c) const {
    if (!c.by_simulation) hints.relations.push_back(c.relation_span);
  }
  template <typename Other>
  void operator()(const Other&) const {}
};

}  // namespace

bool Hints::in_expression(std::uint32_t offset) const { return inside(expressions, offset); }
bool Hints::in_relation(std::uint32_t offset) const { return inside(relations, offset); }
bool Hints::takes_parameter(std::uint32_t name_begin) const {
  return std::find(parameterised_names.begin(), parameterised_names.end(), name_begin) != parameterised_names.end();
}

Hints hints_of(const ast::File& file) {
  Hints hints;
  file.declarations.visit(Collector{hints});
  return hints;
}

}  // namespace iinv::format
