#include <fmt/format.h>

#include "lint/lint.hpp"
#include "lint/root_file.hpp"

namespace iinv::lint {

void trivial_claims(diag::FileId root, const elab::Model& model, diag::Diagnostics& diags) {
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

SyntaxFacts syntax_facts(const elab::LoadedProgram& loaded, const LintOptions& options) {
  return {loaded.files.empty() ? std::nullopt : std::optional<diag::FileId>(root_file(loaded)),
          index::NameUses(loaded.files,
                          options.pedantic ? index::NameUses::Scopes::with_agents : index::NameUses::Scopes::global)};
}

void lint_program(const SyntaxFacts& facts, const elab::Model& model, diag::Diagnostics& diags,
                  const LintOptions& options) {
  if (!facts.root) return;
  unused_declarations(facts.names, *facts.root, model, diags);
  if (options.pedantic) idle_resources(facts.names, *facts.root, model, diags);
  trivial_claims(*facts.root, model, diags);
}

}  // namespace iinv::lint
