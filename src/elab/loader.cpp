#include "elab/loader.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "grammar/parse.hpp"

namespace iinv::elab {

namespace fs = std::filesystem;

namespace {

class Loader {
 public:
  Loader(diag::SourceManager& sources, diag::Diagnostics& diags, const LoadHooks& hooks)
      : sources_(sources), diags_(diags), hooks_(hooks) {}

  void load_root(const fs::path& path) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(path, ec);
    std::string text;
    if (!read(path, text)) {
      const diag::FileId id = sources_.add(path.string(), "");
      diags_.error({id, 0, 0}, "E0100", "cannot read '" + path.string() + "'").help =
          "check that the file exists and is readable";
      return;
    }
    visit(path.string(), canonical, std::move(text));
  }

  void load_memory(const std::string& name, std::string text, const fs::path& base) {
    visit(name, base / name, std::move(text));
  }

  LoadedProgram result() { return std::move(out_); }

 private:
  bool read(const fs::path& path, std::string& text) const {
    if (hooks_.unsaved) {
      std::error_code ec;
      const auto it = hooks_.unsaved->find(fs::weakly_canonical(path, ec));
      if (it != hooks_.unsaved->end()) {
        text = it->second;
        return true;
      }
    }
    return read_source_file(path, text);
  }

  void visit(const std::string& display, const fs::path& canonical, std::string text) {
    state_[canonical] = State::active;
    chain_.push_back(canonical);
    std::shared_ptr<const ast::File> tree = parse(display, canonical, std::move(text));
    const ast::File& file = *tree;
    out_.reading_order.push_back(file.file);
    // An import with a syntax error after its path (already reported) is followed all the same, so the
    // names it brings in are declared and their uses raise no follow-on "unknown name" errors. In source
    // order with the others, so "first declared" stays the first in reading order.
    std::vector<const ast::Import*> imports;
    for (const ast::Import& imp : file.declarations.of<ast::Import>()) imports.push_back(&imp);
    for (const ast::Import& imp : file.broken_imports) imports.push_back(&imp);
    std::stable_sort(imports.begin(), imports.end(),
                     [](const ast::Import* a, const ast::Import* b) { return a->span.begin < b->span.begin; });
    for (const ast::Import* imp : imports) follow(*imp, canonical.parent_path(), fs::path(display).parent_path());
    chain_.pop_back();
    state_[canonical] = State::done;
    out_.files.push_back(std::move(tree));
    out_.paths.push_back(canonical);
  }

  std::shared_ptr<const ast::File> parse(const std::string& display, const fs::path& canonical, std::string text) {
    if (hooks_.syntax) {
      out_.trees_are_the_loaders = false;
      return hooks_.syntax->parse(display, canonical, std::move(text), sources_, diags_);
    }
    const diag::FileId id = sources_.add(display, std::move(text));
    // Made mutable and handed out const: elaboration may release parts of a tree no one else holds
    // (LoadedProgram::trees_are_the_loaders).
    return std::make_shared<ast::File>(grammar::parse(sources_, id, diags_));
  }

  void follow(const ast::Import& imp, const fs::path& dir, const fs::path& display_dir) {
    const fs::path target = dir / imp.path;
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(target, ec);
    auto it = state_.find(canonical);
    if (it != state_.end() && it->second == State::done) return;  // read once
    if (it != state_.end() && it->second == State::active) {
      std::string chain;
      bool on = false;
      for (const fs::path& p : chain_) {
        if (p == canonical) on = true;
        if (on) chain += p.filename().string() + " -> ";
      }
      chain += canonical.filename().string();
      diags_.error(imp.path_span, "E0102", "import cycle: " + chain).help = "remove one of the imports in the cycle";
      return;
    }
    std::string text;
    if (!read(target, text)) {
      diags_.error(imp.path_span, "E0101", "cannot read imported file '" + imp.path + "'").help =
          "import paths are relative to the importing file; until it is read, names it may declare are not "
          "reported as unknown";
      out_.missing.push_back(canonical);
      return;
    }
    visit((display_dir / imp.path).lexically_normal().string(), canonical, std::move(text));
  }

  enum class State { active, done };
  diag::SourceManager& sources_;
  diag::Diagnostics& diags_;
  LoadHooks hooks_;
  std::map<fs::path, State> state_;
  std::vector<fs::path> chain_;
  LoadedProgram out_;
};

}  // namespace

LoadedProgram load_program(const fs::path& root, diag::SourceManager& sources, diag::Diagnostics& diags,
                           const LoadHooks& hooks) {
  Loader loader(sources, diags, hooks);
  loader.load_root(root);
  return loader.result();
}

LoadedProgram load_text(const std::string& name, std::string text, const fs::path& base, diag::SourceManager& sources,
                        diag::Diagnostics& diags, const LoadHooks& hooks) {
  Loader loader(sources, diags, hooks);
  loader.load_memory(name, std::move(text), base);
  return loader.result();
}

bool read_source_file(const fs::path& path, std::string& text) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  // Read at its size: a stream buffer grows by doubling and is then copied, which held up to three times a
  // large spec's text at once.
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.resize(static_cast<std::size_t>(size));
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank while being read
  return true;
}

}  // namespace iinv::elab
