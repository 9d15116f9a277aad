#pragma once
/// Programs loaded again and again as an editor changes their files. A file whose name and text are the
/// same as at its last parse keeps its syntax tree and its file id, so an edit re-parses only the file it
/// changed; elaboration and the lints run on the whole program each time.
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "frontend/program.hpp"

namespace iinv::frontend {

class Workspace {
 public:
  /// Every program loaded here keeps its syntax (LoadOptions::keep_syntax), as its lookups need it.
  explicit Workspace(LoadOptions options = {});

  /// The program rooted at the spec file `root`; `unsaved` texts stand in for files on disk.
  Program load(const std::filesystem::path& root, const elab::UnsavedFiles* unsaved = nullptr);
  /// The program rooted at an open document: `text` is the file at the absolute `path` (imports resolve
  /// beside it).
  Program load_text(const std::filesystem::path& path, std::string text, const elab::UnsavedFiles* unsaved = nullptr);

  /// How many files the last load parsed (the others' trees were reused).
  std::size_t files_parsed() const { return files_parsed_; }

 private:
  class Trees;
  /// One file as last parsed, by its canonical path and the name it is shown by.
  struct Parsed {
    diag::FileId id = 0;
    std::shared_ptr<const ast::File> tree;
    std::vector<diag::Diagnostic> syntax_errors;
  };
  Program finish(Program p, elab::LoadedProgram loaded);

  LoadOptions options_;
  /// Every text parsed and still current; a program's copy shares them.
  diag::SourceManager sources_;
  std::map<std::pair<std::filesystem::path, std::string>, Parsed> parsed_;
  std::size_t files_parsed_ = 0;
};

}  // namespace iinv::frontend
