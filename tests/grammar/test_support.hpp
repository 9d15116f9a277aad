#pragma once
/// Helpers for the grammar tests: parse a string, render programs and diagnostics compactly.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <variant>

#include "ast/declarations.hpp"
#include "diag/diagnostics.hpp"

namespace iinv::grammar::testing {

/// A parsed text with everything needed to inspect it.
struct parsed {
  diag::SourceManager sources;
  diag::Diagnostics diags;
  ast::File file;
  diag::FileId id = 0;

  /// The source text a span covers.
  std::string text(diag::Span span) const;
  /// "line:col: message [code]" per diagnostic, one a line.
  std::string messages() const;
  template <typename T>
  const T& get(std::size_t index) const {
    EXPECT_LT(index, file.declarations.size());
    const T* d = file.declarations.get_if<T>(index);
    if (!d) throw std::logic_error("declaration " + std::to_string(index) + " is of another kind");
    return *d;
  }
};

std::unique_ptr<parsed> parse_text(std::string text, std::string name = "test.iinv");

/// A program as a compact term: `seq(a, par(b, c))`, `until(a; [p & !q | r])`, `if([p]; a; b)`.
std::string show(const ast::Expr& expr);

/// The body of `skill x = PROGRAM;`, shown; "error: ..." with the messages when it does not parse cleanly.
std::string program(const std::string& text);

}  // namespace iinv::grammar::testing
