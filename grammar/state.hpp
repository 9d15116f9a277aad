#pragma once
/// Per-parse state the X3 rules reach through the context: where offsets start, nesting depth, and the
/// innermost construct an error happened in (for messages).
#include <cstdint>
#include <string>

#include "diag/source_file.hpp"

namespace iinv::grammar {

/// Context tag under which parse() injects its parse_state (x3::with).
struct state_tag;

/// Deepest nesting of programs accepted; deeper input is reported, never recursed into (stack safety).
inline constexpr int max_nesting_depth = 256;

struct parse_state {
  const char* base_ = nullptr;  // start of the file text: spans are offsets from here
  diag::FileId file_ = 0;
  int depth_ = 0;
  std::string construct_;  // set by the innermost named rule an expectation failure passes through

  diag::Span span(const char* begin, const char* end) const {
    return {file_, static_cast<std::uint32_t>(begin - base_), static_cast<std::uint32_t>(end - base_)};
  }
};

/// Thrown when programs nest deeper than max_nesting_depth; `where` is the token that went too deep.
struct nesting_too_deep {
  const char* where;
};

/// Special `which()` strings of expectation failures raised by the primitives themselves.
inline constexpr const char* unterminated_string = "@unterminated-string";
inline constexpr const char* number_too_large = "@number-too-large";

}  // namespace iinv::grammar
