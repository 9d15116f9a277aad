#pragma once
/// Character-level rules of docs/language.md §2, shared by the X3 primitives, error messages and recovery.
#include <string>
#include <string_view>

namespace iinv::grammar::lex {

/// A letter: the only way a name may start.
constexpr bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
/// A letter, digit or `_`.
constexpr bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '_'; }
constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }
constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

/// End of the identifier that starts at `p` (which must satisfy is_name_start): `-` only between two
/// name characters, an optional trailing `?`. So `A->B` scans as `A`.
const char* scan_identifier(const char* p, const char* end);

/// Skips whitespace and `#` comments.
const char* skip_trivia(const char* p, const char* end);

/// True for the reserved words of docs/language.md §2.
bool is_keyword(std::string_view word);

/// True for the words that may start a top-level declaration; recovery stops before them.
bool is_declaration_keyword(std::string_view word);

/// The SI factor of a unit (`cm` -> 0.01, `deg` -> pi/180); false when `word` is no unit.
bool unit_factor(std::string_view word, double& factor);

/// End of the token that starts at `p` (not trivia): an identifier, a number, a string (to its quote or
/// the end of the line), a two- or three-character operator, or one byte. Never returns `p` unless p == end.
const char* token_end(const char* p, const char* end);

/// How an error message shows the token at `p`: "`foo`", "the reserved word `if`", "end of file".
std::string describe_token(const char* p, const char* end);

}  // namespace iinv::grammar::lex
