#pragma once
/// How often each name of a program occurs, declarations included, without keeping where: what the lints
/// need (a name that occurs once, at its declaration, is unused), at a fraction of the symbol index's
/// memory, since a wide spec has several occurrences per line and few distinct names per declaration.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "index/name_walk.hpp"

namespace iinv::index {

class NameUses {
 public:
  /// Agents' names (scoped by their protocol) are counted only when asked for: the unused-declaration lint
  /// reads global names alone, and a wide spec has an agent for every two global names.
  enum class Scopes { global, with_agents };
  explicit NameUses(const std::vector<std::shared_ptr<const ast::File>>& files, Scopes scopes = Scopes::global);

  /// A wide spec has tens of thousands of names, each a map node: only what the lints read. A name whose
  /// one occurrence is its declaration is unused.
  struct Uses {
    std::optional<diag::Span> declared_at;  // the first declaration's name, if any
    std::uint32_t occurrences = 0;          // declarations included
    SymbolKind declared_kind{};             // what declared_at declares
  };
  /// (scope, name): scope is an agent's protocol. Copies, not views: the counts outlive the trees they were
  /// counted in, which elaboration may release (elab::elaborate_releasing).
  using ScopedName = std::pair<std::string, std::string>;

  /// By scope and name. An agent re-bound through an alias counts under the protocol the alias names as its
  /// base (the symbol index follows a chain of aliases; the lints read only global names and declarations).
  const std::map<ScopedName, Uses>& names() const { return names_; }

 private:
  std::map<ScopedName, Uses> names_;
};

}  // namespace iinv::index
