#include <algorithm>
#include <string_view>

#include "lint/lint.hpp"

namespace iinv::lint {

namespace {

constexpr std::string_view marker = "# iinv: allow(";

// True when `line` carries `# iinv: allow(..., code, ...)`.
bool allows(std::string_view line, std::string_view code) {
  const std::size_t at = line.find(marker);
  if (at == std::string_view::npos) return false;
  const std::size_t open = at + marker.size();
  const std::size_t close = line.find(')', open);
  std::string_view list = line.substr(open, close == std::string_view::npos ? std::string_view::npos : close - open);
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    std::string_view item = list.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == code) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

bool suppressed(const diag::SourceManager& sources, const diag::Diagnostic& d) {
  if (d.severity != diag::Severity::warning || !sources.contains(d.span.file)) return false;
  const diag::SourceFile& file = sources.file(d.span.file);
  const std::uint32_t line = file.line_column(d.span.begin).line;
  return allows(file.line_text(line), d.code) || (line > 1 && allows(file.line_text(line - 1), d.code));
}

}  // namespace

void apply_suppressions(const diag::SourceManager& sources, diag::Diagnostics& diags) {
  diag::Diagnostics kept;
  for (const diag::Diagnostic& d : diags.items()) {
    if (!suppressed(sources, d)) kept.add(d);
  }
  diags = std::move(kept);
}

}  // namespace iinv::lint
