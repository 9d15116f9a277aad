#pragma once
/// How often each name of a program occurs, declarations included, without keeping where: what the lints
/// need (a name that occurs once, at its declaration, is unused), at a fraction of the symbol index's
/// memory, since a wide spec has several occurrences per line and few distinct names per declaration.
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "index/name_walk.hpp"

namespace iinv::index {

class NameUses {
 public:
  explicit NameUses(const std::vector<std::shared_ptr<const ast::File>>& files);

  /// Ordered by size: a wide spec has tens of thousands of names, each a map node.
  struct Uses {
    diag::Span first;                       // the first occurrence in reading order
    std::optional<diag::Span> declared_at;  // the first declaration's name, if any
    std::uint32_t occurrences = 0;          // declarations included
    SymbolKind first_kind{};                // declared, or expected there
    bool first_is_definition = false;
  };
  using ScopedName = std::pair<std::string_view, std::string_view>;  // (scope, name): scope is an agent's protocol

  /// By scope and name. An agent re-bound through an alias counts under the protocol the alias names as its
  /// base (the symbol index follows a chain of aliases; the lints read only global names and declarations).
  const std::map<ScopedName, Uses>& names() const { return names_; }

 private:
  std::vector<std::shared_ptr<const ast::File>> files_;  // what the views point into
  std::map<ScopedName, Uses> names_;
};

}  // namespace iinv::index
