#include "diag/diagnostics.hpp"

#include "diag/codes.hpp"

#include <algorithm>
#include <tuple>

#include <fmt/format.h>

namespace iinv::diag {

Diagnostic& Diagnostics::error(Span span, std::string code, std::string message) {
  items_.push_back({Severity::error, span, std::move(message), std::move(code), std::nullopt, {}});
  return items_.back();
}

Diagnostic& Diagnostics::warning(Span span, std::string code, std::string message) {
  items_.push_back({Severity::warning, span, std::move(message), std::move(code), std::nullopt, {}});
  return items_.back();
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(
      std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

void Diagnostics::sort_and_unique() {
  auto key = [](const Diagnostic& d) { return std::tie(d.span.file, d.span.begin, d.severity, d.code, d.message); };
  std::stable_sort(items_.begin(), items_.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
  items_.erase(std::unique(items_.begin(), items_.end(),
                           [&](const Diagnostic& a, const Diagnostic& b) { return key(a) == key(b); }),
               items_.end());
}

std::string location(const SourceManager& sources, Span span) {
  if (span.file >= sources.size()) return "<input>";
  const SourceFile& f = sources.file(span.file);
  const LineColumn lc = f.line_column(span.begin);
  return fmt::format("{}:{}:{}", f.name(), lc.line, lc.column);
}

namespace {

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
  }
  return "error";
}

const char* severity_colour(Severity s) {
  switch (s) {
    case Severity::error: return "\x1b[1;31m";
    case Severity::warning: return "\x1b[1;35m";
    case Severity::note: return "\x1b[1;36m";
  }
  return "";
}

void print_snippet(std::ostream& out, const SourceManager& sources, Span span, bool colour) {
  if (span.file >= sources.size()) return;
  const SourceFile& f = sources.file(span.file);
  if (f.text().empty()) return;  // nothing to show (a file that could not be read)
  const LineColumn lc = f.line_column(span.begin);
  const std::string_view text = f.line_text(lc.line);
  const LineColumn end = f.line_column(span.end > span.begin ? span.end : span.begin + 1);
  std::size_t width = end.line == lc.line && end.column > lc.column ? end.column - lc.column : 1;
  width = std::min(width, text.size() >= lc.column ? text.size() - lc.column + 1 : std::size_t{1});
  std::string pad;
  for (std::uint32_t i = 1; i < lc.column && i - 1 < text.size(); ++i) pad += text[i - 1] == '\t' ? '\t' : ' ';
  out << fmt::format("{:>5} | {}\n", lc.line, text);
  out << "      | " << pad << (colour ? "\x1b[1;32m" : "") << '^' << std::string(width > 0 ? width - 1 : 0, '~')
      << (colour ? "\x1b[0m" : "") << '\n';
}

}  // namespace

void print_diagnostic(std::ostream& out, const SourceManager& sources, const Diagnostic& d, bool colour) {
  const std::string where = location(sources, d.span);
  if (colour) {
    out << "\x1b[1m" << where << ":\x1b[0m " << severity_colour(d.severity) << severity_word(d.severity)
        << ":\x1b[0m \x1b[1m" << d.message << "\x1b[0m";
  } else {
    out << where << ": " << severity_word(d.severity) << ": " << d.message;
  }
  if (!d.code.empty()) out << " [" << d.code << "]";
  out << '\n';
  print_snippet(out, sources, d.span, colour);
  // A diagnostic without a help line of its own gets its code's usual fix from the registry.
  const CodeInfo* info = d.help ? nullptr : find_code(d.code);
  if (d.help) out << "      = help: " << *d.help << '\n';
  else if (info) out << "      = help: " << info->help << '\n';
  for (const Note& n : d.notes) {
    out << location(sources, n.span) << ": note: " << n.message << '\n';
    print_snippet(out, sources, n.span, colour);
  }
}

void print_all(std::ostream& out, const SourceManager& sources, const Diagnostics& diags, bool colour) {
  for (const Diagnostic& d : diags.items()) print_diagnostic(out, sources, d, colour);
}

}  // namespace iinv::diag
