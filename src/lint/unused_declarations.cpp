#include <map>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "index/symbol_index.hpp"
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

void unused_declarations(const index::SymbolIndex& names, const elab::LoadedProgram& loaded, const elab::Model& model,
                         diag::Diagnostics& diags) {
  if (loaded.files.empty()) return;
  const diag::FileId root = root_file(loaded);
  if (!states_goals(model, root)) return;
  // Occurrences per scope and name in one pass (references_of per name would be quadratic on large specs).
  std::map<std::pair<std::string_view, std::string_view>, std::size_t> occurrences;
  for (const index::Occurrence& o : names.occurrences()) ++occurrences[{o.scope, o.name}];
  for (const index::Occurrence& o : names.occurrences()) {
    if (!o.definition || o.span.file != root || !o.kind || !used_in_specs(*o.kind)) continue;
    if (occurrences[{o.scope, o.name}] > 1) continue;
    diags
        .warning(o.span, "W0611",
                 fmt::format("{} '{}' is declared but never used", index::symbol_kind_name(*o.kind), o.name))
        .help = "remove it, use it in a claim, or move it to a library file (a file without claims)";
  }
}

}  // namespace iinv::lint
