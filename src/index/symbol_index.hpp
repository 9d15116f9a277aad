#pragma once
/// Every place a spec names something: where each name is declared and where it is used, read off the AST
/// of every file of a program. Names are global to a program (one namespace for all kinds); an agent's
/// name is local to its protocol.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ast/declarations.hpp"
#include "index/name_walk.hpp"

namespace iinv::index {

/// One occurrence of a name. `scope` is the protocol for an agent, empty for a global name.
// `name` and `scope` view the syntax trees' names, which the index keeps alive: a wide spec has several
// occurrences per line, and two strings apiece made the index the front end's largest part.
struct Occurrence {
  std::string_view name;
  std::string_view scope;
  diag::Span span;
  bool definition = false;
  std::optional<SymbolKind> kind;  // known for definitions; for uses, what the place expects
};

/// A top-level declaration (or an agent inside one) for outlines: its whole span and its name's.
struct DeclaredSymbol {
  std::string name;
  SymbolKind kind;
  diag::Span span;
  diag::Span name_span;
  std::vector<DeclaredSymbol> children;  // a protocol's agents
};

/// A claim, for outlines and lenses.
struct ClaimSite {
  diag::Span span;
  std::string text;
};

/// An import's path as written and where.
struct ImportSite {
  std::string path;
  diag::Span path_span;
};

class SymbolIndex {
 public:
  SymbolIndex(const std::vector<std::shared_ptr<const ast::File>>& files, const diag::SourceManager& sources);

  /// The occurrence whose name covers `offset` in `file` (its end included, as a cursor after a name is on it).
  const Occurrence* at(diag::FileId file, std::uint32_t offset) const;
  /// The definition an occurrence refers to; the first one when a name is declared twice.
  const Occurrence* definition_of(const Occurrence& o) const;
  /// Every occurrence (definition included) that refers to the same thing as `o`.
  std::vector<const Occurrence*> references_of(const Occurrence& o) const;
  const ImportSite* import_at(diag::FileId file, std::uint32_t offset) const;

  const std::vector<Occurrence>& occurrences() const { return occurrences_; }
  const std::vector<DeclaredSymbol>& symbols(diag::FileId file) const;
  const std::vector<ClaimSite>& claims(diag::FileId file) const;
  /// True when `name` is declared in `scope` (a protocol for agents, empty for globals).
  bool declares(std::string_view scope, std::string_view name) const;

 private:
  using ScopedName = std::pair<std::string_view, std::string_view>;  // (scope, name)
  std::vector<std::shared_ptr<const ast::File>> files_;              // what the views point into
  std::vector<Occurrence> occurrences_;
  std::map<ScopedName, std::size_t> first_definition_;
  std::map<diag::FileId, std::vector<DeclaredSymbol>> symbols_;
  std::map<diag::FileId, std::vector<ClaimSite>> claims_;
  std::map<diag::FileId, std::vector<ImportSite>> imports_;
  std::map<std::string_view, std::string_view> alias_base_;  // protocol alias -> the protocol it re-binds
  friend class IndexBuilder;
};

}  // namespace iinv::index
