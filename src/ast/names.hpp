#pragma once
/// Names, counted names and literal quantities as written in a spec, each with its span.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diag/source_file.hpp"

namespace iinv::ast {

using diag::Span;

/// An identifier as written.
struct Name {
  std::string text;
  Span span;
};

/// `[N] NAME`; `count` is 1 when not written. Ordered by size, so that the flag takes no padding of its own.
struct CountedName {
  Name name;
  std::uint64_t count = 1;
  Span span;
  bool count_written = false;
};

/// A decimal with an optional unit, already converted to SI (`value`); `written` keeps the source number.
struct Quantity {
  double value = 0;
  double written = 0;
  std::string unit;  // empty when none
  Span span;
};

}  // namespace iinv::ast
