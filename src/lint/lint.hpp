#pragma once
/// Lints (docs/language.md §10, "Lints"): warnings about a program that elaborates, never about what it
/// means. Each has a code; `# iinv: allow(CODE)` on the line or the line above silences it.
#include <optional>
#include <vector>

#include "diag/diagnostics.hpp"
#include "elab/loader.hpp"
#include "elab/model.hpp"
#include "index/name_uses.hpp"

namespace iinv::lint {

/// W0611: names the root file declares and nothing uses, in a file that states claims or designs (a file
/// without them is a library, whose every name is for its importers).
void unused_declarations(const index::NameUses& names, diag::FileId root, const elab::Model& model,
                         diag::Diagnostics& diags);

/// W0612: an agent of the root file whose robot carries resources that no least cover of its demand uses.
void idle_resources(const index::NameUses& names, diag::FileId root, const elab::Model& model,
                    diag::Diagnostics& diags);

/// W0613: a claim of the root file that holds whatever the calculus says: both sides the same.
void trivial_claims(diag::FileId root, const elab::Model& model, diag::Diagnostics& diags);

/// Which lints run: W0612 only when asked (`iinv check --pedantic`), as the paper's robots carry more than
/// most tasks need.
struct LintOptions {
  bool pedantic = false;
};

/// What the lints read of a program's syntax trees, taken before elaboration (which may release parts of
/// the trees): the root file, and the names of every file counted once for all the lints.
struct SyntaxFacts {
  std::optional<diag::FileId> root;  // none when no file could be read
  index::NameUses names;
};
SyntaxFacts syntax_facts(const elab::LoadedProgram& loaded, const LintOptions& options = {});

/// Every lint the options ask for.
void lint_program(const SyntaxFacts& facts, const elab::Model& model, diag::Diagnostics& diags,
                  const LintOptions& options = {});

/// Drops the warnings that an `# iinv: allow(CODE[, CODE...])` comment on their line, or the line above,
/// names. Errors are never silenced.
void apply_suppressions(const diag::SourceManager& sources, diag::Diagnostics& diags);

}  // namespace iinv::lint
