#pragma once
/// One walk over a file's syntax tree that reports every name it declares or uses. The symbol index keeps
/// every place; the lints only count (NameUses). Both read the tree the same way because both use this walk.
#include <cstdint>
#include <string_view>

#include "ast/declarations.hpp"

namespace iinv::index {

enum class SymbolKind : std::uint8_t { resource, robot, skill, protocol, part, scenario, agent, catalogue };
const char* symbol_kind_name(SymbolKind k);

/// What the walk reports. Only `occurrence` must be handled; the rest is what an outline or a lens shows.
class NameVisitor {
 public:
  virtual ~NameVisitor() = default;
  /// A name declared (`definition`) or used where a `kind` is expected; `scope` is the protocol an agent's
  /// name belongs to, empty for the program's global names. Names a recovery left empty are not reported.
  virtual void occurrence(const ast::Name& n, std::string_view scope, bool definition, SymbolKind kind) = 0;
  /// A global declaration and its whole span (after its name's occurrence, if it has a name).
  virtual void declaration(const ast::Name&, SymbolKind, diag::Span /*whole*/) {}
  /// An agent of the protocol declared last, with the span of its whole `agent` item (named or not).
  virtual void agent(const ast::Name&, diag::Span /*item*/) {}
  /// `alias = base with ...`: agents re-bound through the alias belong to the base.
  virtual void alias(std::string_view /*alias*/, std::string_view /*base*/) {}
  virtual void claim(const ast::ClaimDecl&) {}
  virtual void import(const ast::Import&) {}
};

/// Reports every declaration of `file` in order, then its broken imports and broken declarations.
void walk_names(const ast::File& file, NameVisitor& visitor);

}  // namespace iinv::index
