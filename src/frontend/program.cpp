#include "frontend/program.hpp"

#include <algorithm>
#include <map>

#include "elab/elaborate.hpp"

namespace iinv::frontend {

namespace fs = std::filesystem;

namespace {

// Diagnostics come sorted by file id. A workspace's ids are not in reading order (an edited file gets a new
// one), so there the files are put back in the order a fresh load reads them, where its ids count up.
diag::Diagnostics in_reading_order(diag::Diagnostics diags, const std::vector<diag::FileId>& files) {
  if (std::is_sorted(files.begin(), files.end())) return diags;  // a fresh load: nothing to move
  std::map<diag::FileId, std::size_t> rank;
  for (std::size_t i = 0; i < files.size(); ++i) rank.emplace(files[i], i);
  const auto rank_of = [&](diag::FileId f) {
    const auto it = rank.find(f);
    return it != rank.end() ? it->second : files.size() + f;
  };
  std::vector<diag::Diagnostic> items = diags.items();
  std::stable_sort(items.begin(), items.end(), [&](const diag::Diagnostic& a, const diag::Diagnostic& b) {
    return rank_of(a.span.file) < rank_of(b.span.file);
  });
  diag::Diagnostics out;
  for (diag::Diagnostic& d : items) out.add(std::move(d));
  return out;
}

}  // namespace

const index::Occurrence* Program::name_at(diag::FileId file, std::uint32_t offset) const {
  return names ? names->at(file, offset) : nullptr;
}

const index::Occurrence* Program::declaration_at(diag::FileId file, std::uint32_t offset) const {
  const index::Occurrence* o = name_at(file, offset);
  return o ? names->definition_of(*o) : nullptr;
}

void finish_load(Program& p, elab::LoadedProgram loaded, const LoadOptions& options) {
  p.files = loaded.reading_order;
  // A root that could not be read has no tree: it is the last text added.
  if (p.files.empty() && p.sources->size() > 0) p.files.push_back(static_cast<diag::FileId>(p.sources->size() - 1));
  if (!p.files.empty()) p.root_file = p.files.front();
  // The lints' view of the trees is taken first: without keep_syntax, elaboration releases what it has read.
  std::optional<lint::SyntaxFacts> facts;
  if (options.lint) facts.emplace(lint::syntax_facts(loaded, options.lints));
  p.model = options.keep_syntax ? elab::elaborate(loaded, p.diags) : elab::elaborate_releasing(loaded, p.diags);
  if (facts && !p.diags.has_errors()) lint::lint_program(*facts, p.model, p.diags, options.lints);
  lint::apply_suppressions(*p.sources, p.diags);
  p.diags.sort_and_unique();
  p.diags = in_reading_order(std::move(p.diags), p.files);
  if (options.keep_syntax) {
    p.names = std::make_shared<const index::SymbolIndex>(loaded.files, *p.sources);
    p.syntax = std::move(loaded);
  }
}

Program load(const fs::path& root, const LoadOptions& options) {
  Program p;
  p.root = root;
  finish_load(p, elab::load_program(root, *p.sources, p.diags), options);
  return p;
}

Program load_text(const std::string& name, std::string text, const fs::path& base, const LoadOptions& options,
                  const elab::LoadHooks& hooks) {
  Program p;
  p.root = name;
  finish_load(p, elab::load_text(name, std::move(text), base, *p.sources, p.diags, hooks), options);
  return p;
}

}  // namespace iinv::frontend
