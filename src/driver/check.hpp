#pragma once
/// One spec program checked end to end: load, elaborate, decide every claim (kernel-checked).
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "diag/diagnostics.hpp"
#include "elab/model.hpp"
#include "lint/lint.hpp"
#include "prover/claims.hpp"

namespace iinv::driver {

struct CheckedClaim {
  const elab::Claim* source = nullptr;
  prover::ClaimResult result;
};

/// A program and what became of it. `sources` outlives every span in `diags` and `model`.
struct CheckedProgram {
  std::filesystem::path root;
  std::unique_ptr<diag::SourceManager> sources = std::make_unique<diag::SourceManager>();
  diag::Diagnostics diags;
  elab::Model model;
  std::vector<CheckedClaim> claims;
  bool input_errors() const { return diags.has_errors(); }
};

/// Elaborates a loaded program into `p` (its sources and diagnostics already hold the loading's), checks its
/// scenarios and runs the lints: what every front end (the CLI, the language server) does after loading.
void elaborate_and_lint(CheckedProgram& p, const elab::LoadedProgram& loaded, const lint::LintOptions& lints = {});

/// Loads and elaborates a program and runs the lints; claims are not decided yet.
CheckedProgram load(const std::filesystem::path& root, const lint::LintOptions& lints = {});
/// Loads and elaborates text held in memory (tests and fuzzing).
CheckedProgram load_text(const std::string& name, const std::string& text, const lint::LintOptions& lints = {});

/// Every file of a program (the root and what it imports) with the digest of its text.
std::vector<kernel::SourceDigest> source_digests(const diag::SourceManager& sources);

/// Called once per claim, as soon as it is decided (its certificate kernel-checked): a front end may save the
/// certificate and release it there, so that a program's memory does not grow with its number of claims.
using ClaimDecided = std::function<void(const CheckedProgram&, CheckedClaim&)>;

/// Decides every claim of a loaded program (nothing when it has input errors); each certificate records the
/// digests of the program's files.
void decide_all(CheckedProgram& program, const prover::ProverOptions& options, const ClaimDecided& decided = {});

/// The exit code of docs/language.md §8 for a set of checked programs.
int exit_code(const std::vector<CheckedProgram>& programs);

/// `*.iinv` files under each directory (sorted), files as given.
std::vector<std::filesystem::path> expand_inputs(const std::vector<std::string>& inputs);

}  // namespace iinv::driver
