#pragma once
/// A spec program as every front end sees it (the command line, the simulator's commands, the language
/// server): its files' texts, its diagnostics, the elaborated model, and, for an editor, the syntax trees and
/// the index of names that answers "what is named here?".
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "diag/diagnostics.hpp"
#include "elab/loader.hpp"
#include "elab/model.hpp"
#include "index/symbol_index.hpp"
#include "lint/lint.hpp"

namespace iinv::frontend {

struct LoadOptions {
  lint::LintOptions lints;
  /// Lints run only on a program that elaborates: they are about style, not meaning.
  bool lint = true;
  /// Keep the syntax trees and build the index of names (an editor's lookups). `iinv check` lets the trees go
  /// after elaboration, as a large spec's trees outweigh its model.
  bool keep_syntax = false;
};

/// A program and its diagnostics. `sources` outlives every span in `diags`, `model` and `syntax`.
struct Program {
  std::filesystem::path root;
  std::unique_ptr<diag::SourceManager> sources = std::make_unique<diag::SourceManager>();
  diag::Diagnostics diags;
  elab::Model model;
  /// The program's files in the order they were first read, the root first. An editor's workspace keeps
  /// other files in `sources` too, and reuses the ids of the files it did not parse again.
  std::vector<diag::FileId> files;
  diag::FileId root_file = 0;  ///< its text is empty when it could not be read
  /// With LoadOptions::keep_syntax: the syntax trees (imports first) and the names they declare and use.
  elab::LoadedProgram syntax;
  std::shared_ptr<const index::SymbolIndex> names;

  bool input_errors() const { return diags.has_errors(); }
  /// The name written at byte `offset` of `file` (a cursor just after a name is on it); null when there is
  /// none, or the program was loaded without its syntax.
  const index::Occurrence* name_at(diag::FileId file, std::uint32_t offset) const;
  /// Where the name at `offset` is declared: the first declaration in reading order; null when unknown.
  const index::Occurrence* declaration_at(diag::FileId file, std::uint32_t offset) const;
};

/// Reads the spec file `root` and what it imports, elaborates, checks the scenarios and lints.
Program load(const std::filesystem::path& root, const LoadOptions& options = {});

/// The same for text held in memory (tests, fuzzing, the command line's synthetic programs): imports
/// resolve against `base`; `hooks` supply unsaved texts and earlier trees.
Program load_text(const std::string& name, std::string text, const std::filesystem::path& base,
                  const LoadOptions& options = {}, const elab::LoadHooks& hooks = {});

/// Elaborates and lints a loaded program into `p`, whose sources and diagnostics already hold the
/// loading's: the one step after loading that every way of loading shares.
void finish_load(Program& p, elab::LoadedProgram loaded, const LoadOptions& options);

}  // namespace iinv::frontend
