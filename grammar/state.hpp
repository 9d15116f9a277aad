#pragma once
/// Per-parse state the X3 rules reach through the context: where offsets start, nesting depth, and the
/// innermost construct an error happened in (for messages).
#include <cstdint>
#include <string>
#include <vector>

#include "ast/names.hpp"
#include "diag/diagnostics.hpp"
#include "diag/source_file.hpp"

namespace iinv::grammar {

/// Context tag under which parse() injects its parse_state (x3::with).
struct state_tag;

/// Deepest nesting of programs accepted; deeper input is reported, never recursed into (stack safety).
inline constexpr int max_nesting_depth = 256;

/// Stack the recursive rules may use below parse(). The depth cap alone is not enough: one level costs
/// ~1 KB in a release build but over 30 KB with -O0 and AddressSanitizer, where 256 levels overflow 8 MB.
inline constexpr std::uintptr_t max_stack_bytes = std::uintptr_t{4} << 20;

/// Past this many errors a file is most likely not a spec at all; more messages would bury the first.
inline constexpr std::size_t max_errors_per_file = 100;

struct parse_state {
  const char* base_ = nullptr;  // start of the file text: spans are offsets from here
  diag::FileId file_ = 0;
  int depth_ = 0;
  std::uintptr_t stack_base_ = 0;         // frame address of parse(); the stack grows away from it
  std::string construct_;                 // set by the innermost named rule an expectation failure passes through
  diag::Diagnostics* diags_ = nullptr;    // where errors recovered inside a block are reported
  std::size_t errors_ = 0;                // syntax errors so far in this file
  const char* statement_ = nullptr;       // where the current top-level statement starts
  std::vector<ast::Name> broken_agents_;  // agents of the current statement's items dropped after their names

  /// True when another nesting level would exceed max_nesting_depth or max_stack_bytes.
  bool too_deep(std::uintptr_t here) const {
    const std::uintptr_t used = here < stack_base_ ? stack_base_ - here : here - stack_base_;
    return depth_ >= max_nesting_depth || used > max_stack_bytes;
  }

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
