#pragma once
/// Diagnostics collected from every phase, sorted and printed with the source line and a caret.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "diag/source_file.hpp"

namespace iinv::diag {

enum class Severity { error, warning, note };

/// A secondary location attached to a diagnostic ("first declared here").
struct Note {
  Span span;
  std::string message;
};

/// One message at one place. `code` is a stable identifier such as "E0101".
struct Diagnostic {
  Severity severity = Severity::error;
  Span span;
  std::string message;
  std::string code;
  std::optional<std::string> help;  // how to fix it, when we know
  std::vector<Note> notes;
};

/// Collects diagnostics; the phases never throw for user errors.
class Diagnostics {
 public:
  Diagnostic& error(Span span, std::string code, std::string message);
  Diagnostic& warning(Span span, std::string code, std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }

  bool has_errors() const;
  std::size_t error_count() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  /// Sorts by file, position, then severity, and drops exact duplicates.
  void sort_and_unique();

 private:
  std::vector<Diagnostic> items_;
};

/// Renders `file:line:col: error: message [code]`, the source line and a caret.
void print_diagnostic(std::ostream& out, const SourceManager& sources, const Diagnostic& d, bool colour);
void print_all(std::ostream& out, const SourceManager& sources, const Diagnostics& diags, bool colour);

/// `name:line:col` of a span's start.
std::string location(const SourceManager& sources, Span span);

}  // namespace iinv::diag
