// `iinv explain CODE`: a diagnostic code's page from the registry (src/diag/codes.cpp); without a code, the list.
#include <iostream>
#include <sstream>
#include <string_view>

#include "cli/common.hpp"
#include "cli/output_format.hpp"
#include "diag/codes.hpp"
#include "diag/edit_distance.hpp"

namespace iinv::cli {

namespace {

// Words of `text` in lines of at most `width` characters (a longer word gets a line of its own).
std::string wrap(std::string_view text, std::size_t width) {
  std::string out, line;
  std::istringstream words{std::string(text)};
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line + "\n";
}

std::string page(const diag::CodeInfo& c) {
  std::ostringstream out;
  out << c.code << ": " << c.meaning << "\n\n" << wrap(c.fix, 100) << "\n";
  if (!c.example.empty()) {
    out << "Example (" << (c.trigger.empty() ? "`iinv check` reports " : std::string(c.trigger) + " reports ") << c.code
        << "):\n";
    std::istringstream lines{std::string(c.example)};
    for (std::string line; std::getline(lines, line);) out << "    " << line << "\n";
    out << "\n";
  } else {
    out << "Triggered by: " << c.trigger << "\n\n";
  }
  out << "Fix: " << c.help << "\nDocumented in " << c.docs << ".\n";
  return out.str();
}

int run_explain(const std::string& code, const CommonOptions& o) {
  if (code.empty()) {
    std::ostringstream out;
    for (const diag::CodeInfo& c : diag::all_codes()) out << c.code << "  " << c.meaning << "\n";
    return emit(o, out.str()) ? 0 : 2;
  }
  if (const diag::CodeInfo* c = diag::find_code(code)) return emit(o, page(*c)) ? 0 : 2;
  std::vector<std::string> names;
  for (const diag::CodeInfo& c : diag::all_codes()) names.emplace_back(c.code);
  std::cerr << "iinv explain: error: no diagnostic code '" << code << "'";
  if (auto guess = diag::closest_name(code, names)) std::cerr << "; did you mean '" << *guess << "'?";
  std::cerr << "\n  = help: `iinv explain` lists every code\n";
  return 2;
}

}  // namespace

Action register_explain(CLI::App& app, CommonOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("explain", "What a diagnostic code means, an example and the fix (no code: the list)");
  auto code = std::make_shared<std::string>();
  cmd->add_option("code", *code, "A code such as E0410");
  cmd->add_option("--format", o.format, "Output format: text");
  cmd->add_option("-o,--output", o.output, "Write the page to this file (atomically)");
  return with_formats("explain", o, {"text"}, [code, &o] { return run_explain(*code, o); });
}

}  // namespace iinv::cli
