#pragma once
/// One spec program checked end to end: loaded by the front end, then every claim decided (kernel-checked).
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "diag/diagnostics.hpp"
#include "elab/model.hpp"
#include "frontend/program.hpp"
#include "lint/lint.hpp"
#include "prover/claims.hpp"

namespace iinv::driver {

struct CheckedClaim {
  const elab::Claim* source = nullptr;
  prover::ClaimResult result;
};

/// A program and what became of its claims.
struct CheckedProgram : frontend::Program {
  CheckedProgram() = default;
  explicit CheckedProgram(frontend::Program loaded) : frontend::Program(std::move(loaded)) {}
  std::vector<CheckedClaim> claims;
};

/// Loads a program through the front end (elaborated, scenarios checked, linted); claims are not decided yet.
CheckedProgram load(const std::filesystem::path& root, const lint::LintOptions& lints = {});
/// The same for text held in memory (tests, fuzzing, the command line's synthetic programs); imports
/// resolve against the current directory.
CheckedProgram load_text(const std::string& name, const std::string& text, const lint::LintOptions& lints = {});

/// Every file of a program (the root and what it imports) with the digest of its text.
std::vector<kernel::SourceDigest> source_digests(const frontend::Program& program);

/// Drops what only a full report of the claim reads: both sides, the searches' problems, trees and
/// installations, and the certificate. Kept: the statement, the verdict, the kernel's word and the nodes
/// spent, which the exit code and the summary read. A front end that has rendered a claim calls it, so that
/// a program's memory does not grow with its number of claims.
void release_evidence(CheckedClaim& claim);

/// Called once per claim, as soon as it is decided (its certificate kernel-checked): a front end may save the
/// certificate and release it there, so that a program's memory does not grow with its number of claims.
using ClaimDecided = std::function<void(const CheckedProgram&, CheckedClaim&)>;

/// Decides every claim of a loaded program (nothing when it has input errors); each certificate records the
/// digests of the program's files. With `jobs` other than 1 (0: one per hardware thread) the claims are
/// decided on that many threads; `decided` is still called on this thread, in the claims' order, and every
/// result is the same as with one.
void decide_all(CheckedProgram& program, const prover::ProverOptions& options, const ClaimDecided& decided = {},
                std::size_t jobs = 1);

/// The exit code of docs/language.md §8 for a set of checked programs.
int exit_code(const std::vector<CheckedProgram>& programs);

/// `*.iinv` files under each directory (sorted), files as given.
std::vector<std::filesystem::path> expand_inputs(const std::vector<std::string>& inputs);

}  // namespace iinv::driver
