// `iinv fmt [--check] [FILES|DIRS|-]`: rewrites spec files in the canonical layout (src/format/).
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>

#include "cli/common.hpp"
#include "elab/loader.hpp"
#include "format/format.hpp"
#include "report/output.hpp"
#include "report/style.hpp"

namespace iinv::cli {

namespace {

namespace fs = std::filesystem;

struct FmtOptions {
  std::vector<std::string> inputs;
  bool check = false;
};

enum class Outcome { unchanged, changed, failed };

// Formats one text; prints its syntax errors and returns nothing when it has any.
std::optional<std::string> formatted(const std::string& name, std::string text) {
  diag::SourceManager sources;
  const diag::FileId id = sources.add(name, std::move(text));
  diag::Diagnostics diags;
  try {
    std::optional<std::string> out = format::format_file(sources, id, diags);
    if (!out) diag::print_all(std::cerr, sources, diags, report::terminal_style(2).colour);
    return out;
  } catch (const std::logic_error& e) {
    std::cerr << "iinv fmt: internal error: " << e.what() << "; the file is left as it is\n";
    return std::nullopt;
  }
}

Outcome format_path(const fs::path& path, bool check) {
  std::string text;
  if (!elab::read_source_file(path, text)) {
    std::cerr << "error[E0100]: cannot read '" << path.string() << "'\n  = help: check the path and its permissions\n";
    return Outcome::failed;
  }
  const std::optional<std::string> out = formatted(path.string(), text);
  if (!out) return Outcome::failed;
  if (*out == text) return Outcome::unchanged;
  if (check) {
    std::cout << path.string() << ": not in the canonical layout (run `iinv fmt " << path.string() << "`)\n";
    return Outcome::changed;
  }
  if (const std::string err = report::write_atomically(path, *out); !err.empty()) {
    std::cerr << "iinv fmt: error: " << err << "\n";
    return Outcome::failed;
  }
  std::cout << "formatted " << path.string() << "\n";
  return Outcome::changed;
}

int format_stdin(bool check) {
  const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  const std::optional<std::string> out = formatted("<stdin>", text);
  if (!out) return 2;
  if (check) return *out == text ? 0 : 1;
  std::cout << *out;
  return 0;
}

int run_fmt(const FmtOptions& f) {
  if (f.inputs.size() == 1 && f.inputs[0] == "-") return format_stdin(f.check);
  const std::vector<fs::path> files =
      driver::expand_inputs(f.inputs.empty() ? std::vector<std::string>{"."} : f.inputs);
  if (files.empty()) {
    std::cerr << "iinv fmt: error: no .iinv files in " << (f.inputs.empty() ? "this directory" : "the given paths")
              << "\n  = help: name files or directories, or `-` to format standard input\n";
    return 2;
  }
  bool failed = false, changed = false;
  for (const fs::path& path : files) {
    const Outcome o = format_path(path, f.check);
    failed = failed || o == Outcome::failed;
    changed = changed || o == Outcome::changed;
  }
  if (failed) return 2;
  return f.check && changed ? 1 : 0;
}

}  // namespace

Action register_fmt(CLI::App& app, CommonOptions&) {
  CLI::App* cmd = app.add_subcommand("fmt", "Rewrite spec files in the canonical layout (comments kept)");
  auto f = std::make_shared<FmtOptions>();
  cmd->add_option("inputs", f->inputs, "Files or directories (searched for *.iinv); `-` formats standard input");
  cmd->add_flag("--check", f->check, "Change nothing; list the files not in the layout and exit 1 if any");
  return [f] { return run_fmt(*f); };
}

}  // namespace iinv::cli
