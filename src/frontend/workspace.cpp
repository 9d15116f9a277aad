#include "frontend/workspace.hpp"

#include "grammar/parse.hpp"

namespace iinv::frontend {

namespace fs = std::filesystem;

/// The loader's source of trees: the last parse of a file when its text is unchanged, else a fresh one,
/// which replaces it (the old text is released; programs that hold it keep their copy).
class Workspace::Trees : public elab::SyntaxSource {
 public:
  explicit Trees(Workspace& w) : w_(w) {}

  std::shared_ptr<const ast::File> parse(const std::string& display, const fs::path& canonical, std::string text,
                                         diag::SourceManager& sources, diag::Diagnostics& diags) override {
    Parsed& slot = w_.parsed_[{canonical, display}];
    if (slot.tree && sources.file(slot.id).text() == text) {
      for (const diag::Diagnostic& d : slot.syntax_errors) diags.add(d);
      return slot.tree;
    }
    if (slot.tree) sources.release(slot.id);
    slot.id = sources.add(display, std::move(text));
    diag::Diagnostics own;
    slot.tree = std::make_shared<const ast::File>(grammar::parse(sources, slot.id, own));
    slot.syntax_errors = own.items();
    for (const diag::Diagnostic& d : own.items()) diags.add(d);
    ++w_.files_parsed_;
    return slot.tree;
  }

 private:
  Workspace& w_;
};

Workspace::Workspace(LoadOptions options) : options_(std::move(options)) { options_.keep_syntax = true; }

Program Workspace::finish(Program p, elab::LoadedProgram loaded) {
  *p.sources = sources_;  // the program's own manager, sharing the texts: later edits do not touch it
  finish_load(p, std::move(loaded), options_);
  return p;
}

Program Workspace::load(const fs::path& root, const elab::UnsavedFiles* unsaved) {
  files_parsed_ = 0;
  Trees trees(*this);
  Program p;
  p.root = root;
  elab::LoadedProgram loaded = elab::load_program(root, sources_, p.diags, {unsaved, &trees});
  return finish(std::move(p), std::move(loaded));
}

Program Workspace::load_text(const fs::path& path, std::string text, const elab::UnsavedFiles* unsaved) {
  files_parsed_ = 0;
  Trees trees(*this);
  Program p;
  p.root = path;
  elab::LoadedProgram loaded =
      elab::load_text(path.string(), std::move(text), path.parent_path(), sources_, p.diags, {unsaved, &trees});
  return finish(std::move(p), std::move(loaded));
}

}  // namespace iinv::frontend
