#include "cli/common.hpp"

#include <filesystem>
#include <iostream>

#include "cli/progress.hpp"
#include "diag/edit_distance.hpp"
#include "report/output.hpp"
#include "report/style.hpp"
#include "report/wrap.hpp"

namespace iinv::cli {

namespace fs = std::filesystem;

void add_common(CLI::App& cmd, CommonOptions& o, bool with_files, const std::vector<std::string>& formats) {
  if (with_files)
    cmd.add_option("-f,--file", o.spec_files, "Spec file to read (repeatable; default: *.iinv here)")
        ->allow_extra_args(false);
  std::string names;
  for (const std::string& f : formats) names += (names.empty() ? "" : "|") + f;
  cmd.add_option("--format", o.format,
                 "Output format: " + names + " (default: -o's extension, else " + formats.front() + ")");
  cmd.add_option("-o,--output", o.output, "Write the result to this file (atomically)");
  cmd.add_option("--cert-dir", o.cert_dir, "Save every claim's certificate in this directory");
  cmd.add_option("--budget", o.budget,
                 "Search nodes per claim (both directions, R* and the evidence together) before a verdict is "
                 "'unknown (budget)'")
      ->capture_default_str();
  cmd.add_option("--time-limit", o.time_limit,
                 "Seconds per claim besides the budget; ends a search like an empty budget (verdicts then depend "
                 "on the machine's speed)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("-v,--verbose", o.verbose, "Print the proof of every claim, not only of those that fail");
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == word) return std::nullopt;
    names.push_back(sub->get_name());
  }
  std::string message = "iinv: error: unknown command '" + word + "'";
  if (auto guess = diag::closest_name(word, names)) message += "; did you mean '" + *guess + "'?";
  std::string all;
  for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
  return message + "\n  = help: the commands are " + all + " (`iinv --help`)\n";
}

std::vector<std::string> spec_inputs(const CommonOptions& o) {
  if (!o.spec_files.empty()) return o.spec_files;
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(".", ec)) {
    if (e.is_regular_file() && e.path().extension() == ".iinv") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

const driver::CheckedProgram* LoadedSpecs::find(const std::string& name) const {
  for (const driver::CheckedProgram& p : programs) {
    if (p.model.protocol(name) || p.model.skills.find(name)) return &p;
  }
  return nullptr;
}

void print_diagnostics(const driver::CheckedProgram& p) {
  diag::print_all(std::cerr, *p.sources, p.diags, report::terminal_style(2).colour);
}

LoadedSpecs load_specs(const CommonOptions& o) {
  LoadedSpecs out;
  const auto inputs = spec_inputs(o);
  if (inputs.empty()) {
    std::cerr << "iinv: no spec files: pass -f FILE.iinv, or run where *.iinv files are\n";
    out.ok = false;
  }
  for (const std::string& in : inputs) {
    out.programs.push_back(driver::load(in));
    print_diagnostics(out.programs.back());
    out.ok = out.ok && !out.programs.back().input_errors();
  }
  return out;
}

bool emit(const CommonOptions& o, const std::string& content) {
  if (o.output.empty()) {
    std::cout << content;
    return true;
  }
  const std::string err = report::write_atomically(o.output, content);
  if (!err.empty()) {
    std::cerr << "iinv: " << err << "\n";
    return false;
  }
  return true;
}

report::Style text_style(const CommonOptions& o) {
  return o.output.empty() ? report::terminal_style(1) : report::Style{};
}

bool emit_text(const CommonOptions& o, const std::string& text) {
  const std::optional<std::size_t> width = o.output.empty() ? report::terminal_width(1) : std::nullopt;
  return emit(o, width ? report::wrap_lines(text, *width) : text);
}

prover::ProverOptions prover_options(const CommonOptions& o) {
  prover::ProverOptions p;
  p.budget = o.budget;
  p.time_limit = o.time_limit;
  p.observer = terminal_progress();
  // R* only explains a claim that fails; -v prints every claim's proof, so it searches them all.
  p.least = o.verbose ? prover::LeastAdditions::always : prover::LeastAdditions::when_not_as_written;
  return p;
}

driver::CheckedProgram load_merged(const CommonOptions& o, const std::string& extra) {
  const std::vector<std::string> inputs = spec_inputs(o);
  std::string text;
  for (const std::string& f : inputs) {
    std::error_code ec;
    text += "import \"" + fs::absolute(f, ec).string() + "\";\n";
  }
  text += extra;
  driver::CheckedProgram p = driver::load_text("<command line>", text);
  print_diagnostics(p);
  if (o.spec_files.empty() && inputs.size() > 1 && p.input_errors()) {
    // The default input joins files that may be separate programs: say which, and how to pick one.
    std::string names;
    for (const std::string& f : inputs) names += (names.empty() ? "" : ", ") + fs::path(f).filename().string();
    std::cerr << "iinv: note: read the " << inputs.size() << " *.iinv files of this directory as one program: " << names
              << "\n  = help: if they are separate programs, name the one you mean with -f FILE\n";
  }
  return p;
}

std::optional<calc::Protocol> side_or_error(const driver::CheckedProgram& p, const std::string& name) {
  if (auto side = p.model.side(name)) return side;
  std::vector<std::string> names;
  for (const calc::Protocol& pr : p.model.protocols) names.push_back(pr.name);
  for (const calc::Skill& s : p.model.skills.all()) names.push_back(s.name);
  std::cerr << "iinv: error: unknown protocol or skill '" << name << "'";
  if (auto guess = diag::closest_name(name, names)) std::cerr << "; did you mean '" << *guess << "'?";
  std::cerr << "\n  (names come from the -f files, or the *.iinv files of the current directory)\n";
  return std::nullopt;
}

}  // namespace iinv::cli
