#include "format/format.hpp"

#include <stdexcept>

#include "format/hints.hpp"
#include "format/layout.hpp"
#include "format/scan.hpp"
#include "grammar/parse.hpp"

namespace iinv::format {

namespace {

bool same_tokens(const std::vector<Token>& a, const std::vector<Token>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].kind != b[i].kind || a[i].text != b[i].text) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> format_file(const diag::SourceManager& sources, diag::FileId file,
                                       diag::Diagnostics& diags) {
  diag::Diagnostics syntax;
  const ast::File tree = grammar::parse(sources, file, syntax);
  const bool broken = syntax.has_errors();
  for (const diag::Diagnostic& d : syntax.items()) diags.add(d);
  if (broken) return std::nullopt;

  const std::string& text = sources.file(file).text();
  const std::vector<Token> tokens = scan(text);
  std::vector<Line> lines = lay_out(tokens, hints_of(tree));
  align(lines);
  std::string out = render(lines);
  // The layout only moves whitespace; a token stream that differs would be a defect of the formatter, and
  // writing it would change the user's program.
  if (!same_tokens(tokens, scan(out))) {
    throw std::logic_error("iinv fmt would change the tokens of " + sources.file(file).name());
  }
  return out;
}

}  // namespace iinv::format
