#include <fmt/format.h>

#include "lint/lint.hpp"
#include "lint/root_file.hpp"

namespace iinv::lint {

void trivial_claims(const elab::LoadedProgram& loaded, const elab::Model& model, diag::Diagnostics& diags) {
  if (loaded.files.empty()) return;
  const diag::FileId root = root_file(loaded);
  for (const elab::Claim& c : model.claims) {
    if (c.span.file != root || c.lhs != c.rhs) continue;
    // `A <=k A + R` and `A =k A` hold by reflexivity whatever A needs; under `not` they can only fail.
    diags
        .warning(c.span, "W0613",
                 fmt::format("'{}' compares '{}' with itself: it {} whatever the calculus says", c.text, c.lhs,
                             c.negated ? "fails" : "holds"))
        .help = "compare two different protocols or skills";
  }
}

void lint_program(const elab::LoadedProgram& loaded, const elab::Model& model, diag::Diagnostics& diags,
                  const LintOptions& options) {
  const index::NameUses names(
      loaded.files, options.pedantic ? index::NameUses::Scopes::with_agents : index::NameUses::Scopes::global);
  unused_declarations(names, loaded, model, diags);
  if (options.pedantic) idle_resources(names, loaded, model, diags);
  trivial_claims(loaded, model, diags);
}

}  // namespace iinv::lint
