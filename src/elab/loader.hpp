#pragma once
/// Reads a spec file and everything it imports, each file once; an import cycle is an error naming the chain.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ast/declarations.hpp"
#include "diag/diagnostics.hpp"

namespace iinv::elab {

/// The parsed files of one program, imports first (a file precedes the files that import it). The trees are
/// shared: an editor's workspace hands the tree of an unchanged file to every later load.
struct LoadedProgram {
  std::vector<std::shared_ptr<const ast::File>> files;
  /// The files' ids in the order they were first read, the root first (a fresh load's ids count up so).
  std::vector<diag::FileId> reading_order;
  std::vector<std::filesystem::path> paths;  // canonical, one per file
  /// Imports that could not be read (E0101), canonical: a deleted or renamed file still affects its importers.
  std::vector<std::filesystem::path> missing;
  /// Whether the loader parsed every tree itself (none came from a SyntaxSource's cache), so that they are
  /// mutable objects behind their const pointers.
  bool trees_are_the_loaders = true;
};

/// Texts that stand in for files on disk, by canonical path: an editor's unsaved documents.
using UnsavedFiles = std::map<std::filesystem::path, std::string>;

/// Where the loader gets a file's syntax tree. Without one, every file is parsed; an editor's workspace keeps
/// the trees of the files whose text has not changed since its last load.
class SyntaxSource {
 public:
  virtual ~SyntaxSource() = default;
  /// The tree of `text`, read from `canonical` and shown as `display`. As a fresh parse would, the text is
  /// in `sources` (at the tree's file id) and the file's syntax errors are added to `diags`.
  virtual std::shared_ptr<const ast::File> parse(const std::string& display, const std::filesystem::path& canonical,
                                                 std::string text, diag::SourceManager& sources,
                                                 diag::Diagnostics& diags) = 0;
};

/// What a load reads besides the disk: unsaved texts, and trees parsed before. Both may be null.
struct LoadHooks {
  const UnsavedFiles* unsaved = nullptr;
  SyntaxSource* syntax = nullptr;
};

LoadedProgram load_program(const std::filesystem::path& root, diag::SourceManager& sources, diag::Diagnostics& diags,
                           const LoadHooks& hooks = {});

/// The whole text of a regular file, or false when it is not one or cannot be read (no diagnostic: the caller
/// says what the file was for). The loader's own way of reading sources, shared with the language server.
bool read_source_file(const std::filesystem::path& path, std::string& text);

/// Parses text given in memory (tests, fuzzing, an editor's document) as the root of a program; imports
/// resolve against `base`, and an import of a file in `hooks.unsaved` reads that text instead of the disk.
LoadedProgram load_text(const std::string& name, std::string text, const std::filesystem::path& base,
                        diag::SourceManager& sources, diag::Diagnostics& diags, const LoadHooks& hooks = {});

}  // namespace iinv::elab
