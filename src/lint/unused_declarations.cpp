#include <fmt/format.h>

#include "lint/lint.hpp"
#include "lint/root_file.hpp"

namespace iinv::lint {

namespace {

// Kinds whose only use is inside the language. Parts are read by `iinv mems`, agents by their protocol's
// text, so neither is ever unused in this sense.
bool used_in_specs(index::SymbolKind k) {
  switch (k) {
    case index::SymbolKind::resource:
    case index::SymbolKind::robot:
    case index::SymbolKind::skill:
    case index::SymbolKind::protocol:
    case index::SymbolKind::scenario:
    case index::SymbolKind::catalogue: return true;
    default: return false;
  }
}

}  // namespace

void unused_declarations(const index::NameUses& names, diag::FileId root, const elab::Model& model,
                         diag::Diagnostics& diags) {
  if (!states_goals(model, root)) return;
  for (const auto& [name, uses] : names.names()) {
    // Used nowhere: its declaration is its only occurrence (a name declared twice is an error already).
    if (uses.occurrences > 1 || !uses.declared_at || uses.declared_at->file != root ||
        !used_in_specs(uses.declared_kind))
      continue;
    diags
        .warning(
            *uses.declared_at, "W0611",
            fmt::format("{} '{}' is declared but never used", index::symbol_kind_name(uses.declared_kind), name.second))
        .help = "remove it, use it in a claim, or move it to a library file (a file without claims)";
  }
}

}  // namespace iinv::lint
