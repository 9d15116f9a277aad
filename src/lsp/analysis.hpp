#pragma once
/// One open document checked as the root of its program by the front end's workspace (imports followed from
/// disk or the editor's other documents; unchanged files not parsed again), with the positions LSP speaks
/// in. Immutable once built, so the claim checker can read it from its own thread.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elab/loader.hpp"
#include "frontend/program.hpp"
#include "frontend/workspace.hpp"
#include "index/symbol_index.hpp"
#include "lsp/json_rpc.hpp"
#include "lsp/text_positions.hpp"

namespace iinv::lsp {

// The index of names is the front end's (src/index), shared with the command line's lints.
using index::ClaimSite;
using index::DeclaredSymbol;
using index::ImportSite;
using index::Occurrence;
using index::symbol_kind_name;
using index::SymbolIndex;
using index::SymbolKind;

struct Analysis {
  frontend::Program program;                 // sources, diagnostics, model, syntax trees
  std::shared_ptr<const SymbolIndex> index;  // the program's names
  std::vector<std::filesystem::path> paths;  // per FileId: the file's absolute path (empty if not the program's)
  std::map<diag::FileId, LineIndex> lines;   // the program's files
  diag::FileId root_file = 0;
  std::string root_uri;  // the client's URI for the root (it need not be a `file:` URI)

  /// The file of a program with this path, if the program read it.
  std::optional<diag::FileId> file_of(const std::filesystem::path& path) const;
  std::string uri(diag::FileId file) const {
    return file == root_file && !root_uri.empty() ? root_uri : uri_of_path(paths.at(file));
  }
  json range(diag::Span span, PositionEncoding encoding) const;
  json location(diag::Span span, PositionEncoding encoding) const;
  std::uint32_t offset(diag::FileId file, Position p, PositionEncoding encoding) const;
  const std::string& text(diag::FileId file) const { return program.sources->file(file).text(); }
};

/// Checks `text` as the file at `path` (absolute; imports resolve beside it), known to the client as `uri`;
/// an import of a file in `unsaved` (the client's other open documents) reads that text, not the disk.
std::shared_ptr<const Analysis> analyze(frontend::Workspace& workspace, const std::filesystem::path& path,
                                        std::string text, const std::string& uri = "",
                                        const elab::UnsavedFiles* unsaved = nullptr);

/// The root file's diagnostics in LSP form. An error inside an imported file is shown on the import that
/// brought it in, pointing at the error as related information.
json lsp_diagnostics(const Analysis& a, PositionEncoding encoding);

/// The name a diagnostic suggests ("did you mean 'X'?"), if any.
std::optional<std::string> suggested_name(const std::string& message);

/// A position from an LSP `{line, character}` object; nullopt when it is not one.
std::optional<Position> position_of(const json& j);

}  // namespace iinv::lsp
