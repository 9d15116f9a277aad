#pragma once
/// Error recovery and syntax-error messages, kept apart from the X3 rules (plain functions on text).
#include <optional>
#include <string>
#include <string_view>

#include "diag/diagnostics.hpp"
#include "grammar/state.hpp"

namespace iinv::grammar {

/// Where parsing resumes after a syntax error in the statement starting at `begin` (error at `error`):
/// after the next `;` outside braces, after the `}` that closes the statement's block, or before the next
/// declaration keyword (a statement that lost its `;` or `}`). Always past `begin` when begin < end.
const char* recover(const char* begin, const char* error, const char* end);

/// Where parsing resumes after a syntax error in a block item (a protocol item, a scenario entry) that
/// starts at `begin`: after its `;`, or before the `}` that closes the block or a declaration keyword.
const char* recover_item(const char* begin, const char* error, const char* end);

/// Reports a failed expectation: `which` is what X3 expected (a rule name, a literal, a special marker).
/// Returns where recovery should start: `where`, or past a reserved word misused as a name (so that
/// `claim a <= skill;` is one error, not a second one for a `skill` statement).
const char* report_expectation(diag::Diagnostics& diags, const parse_state& state, const char* where, const char* end,
                               std::string_view which);

/// True when the token at `token` starts a new declaration (or is the end of the file): a statement
/// that stops right before it has only lost its `;`.
bool starts_declaration(const char* token, const char* end);
/// True when the token at `token` starts a protocol item or closes the block (`}`).
bool starts_protocol_item(const char* token, const char* end);

/// Reports a `;` missing at the end of `construct` (which began at `begin`; the next token is at `next`),
/// at the end of the statement's last token, where the `;` belongs. The statement is kept.
void report_missing_semicolon(diag::Diagnostics& diags, const parse_state& state, const char* begin, const char* next,
                              const char* end, std::string_view construct);

/// Reports a statement that starts with no declaration keyword; returns the keyword it suggests instead
/// (a misspelt `robots` gives "robot"), if any.
std::optional<std::string> report_no_declaration(diag::Diagnostics& diags, const parse_state& state, const char* where,
                                                 const char* end);

/// Reports a program nested deeper than max_nesting_depth.
void report_too_deep(diag::Diagnostics& diags, const parse_state& state, const char* where, const char* end);

/// Error codes of the grammar (E00xx).
namespace codes {
inline constexpr const char* syntax = "E0001";
inline constexpr const char* reserved_word = "E0002";
inline constexpr const char* too_deep = "E0003";
inline constexpr const char* unterminated_string = "E0004";
inline constexpr const char* number_too_large = "E0005";
inline constexpr const char* too_many_errors = "E0006";
}  // namespace codes

}  // namespace iinv::grammar
