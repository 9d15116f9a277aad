#include "grammar/recovery.hpp"

#include <string>
#include <vector>

#include "diag/edit_distance.hpp"
#include "grammar/lexical.hpp"

namespace iinv::grammar {

namespace {

const std::vector<std::string>& declaration_keywords() {
  static const std::vector<std::string> words = {"resource", "robot",  "skill",    "protocol",
                                                 "claim",    "import", "scenario", "part"};
  return words;
}

std::string_view token_text(const char* p, const char* end) {
  return {p, static_cast<std::size_t>(lex::token_end(p, end) - p)};
}

// The span of the token at (or after trivia from) `where`; empty at the end of the file.
diag::Span token_span(const parse_state& state, const char* where, const char* end) {
  const char* p = lex::skip_trivia(where, end);
  return state.span(p, lex::token_end(p, end));
}

bool is_reserved_word_at(const char* p, const char* end) {
  return p < end && lex::is_name_start(*p) && lex::is_keyword(token_text(p, end));
}

// X3 spells literals as `';'` and `"->"`; messages use single quotes for both.
std::string readable(std::string_view which) {
  if (which.size() >= 2 && which.front() == '"' && which.back() == '"') {
    return "'" + std::string(which.substr(1, which.size() - 2)) + "'";
  }
  // A parser without a readable name would show a mangled type name: say something true instead.
  if (which.find("boost") != std::string_view::npos || which.find("iinv") != std::string_view::npos) {
    return "valid syntax";
  }
  return std::string(which);
}

// Roles that a reserved word can be mistaken for.
bool names_a_name(std::string_view expected) {
  for (std::string_view role : {"name", "label", "kind", "key", "value"}) {
    if (expected.find(role) != std::string_view::npos) return true;
  }
  return false;
}

// The brace depth at `error`, counted from `begin`, decides which `;` or `}` ends the statement.
int depth_at(const char* begin, const char* error, const char* end) {
  int depth = 0;
  for (const char* p = lex::skip_trivia(begin, end); p < error && p < end; p = lex::skip_trivia(p, end)) {
    if (*p == '{') ++depth;
    if (*p == '}' && depth > 0) --depth;
    p = lex::token_end(p, end);
  }
  return depth;
}

// Skips from `error` to the end of what started at `begin`. `in_block`: the `}` that closes the enclosing
// block is left for the block to consume.
const char* skip_to_end(const char* begin, const char* error, const char* end, bool in_block) {
  int depth = depth_at(begin, error, end);
  for (const char* p = lex::skip_trivia(error < begin ? begin : error, end); p < end; p = lex::skip_trivia(p, end)) {
    const char* next = lex::token_end(p, end);
    if (p > begin && lex::is_name_start(*p) && lex::is_declaration_keyword(token_text(p, end))) return p;
    if (*p == '{') {
      ++depth;
    } else if (*p == '}') {
      if (in_block && depth == 0) return p;
      if (depth <= 1) return next;
      --depth;
    } else if (*p == ';' && depth == 0) {
      return next;
    }
    p = next;
  }
  return end;
}

// Whether the token before `token` (across spaces) ends in a digit.
bool follows_number(const char* base, const char* token) {
  const char* p = token;
  while (p > base && (p[-1] == ' ' || p[-1] == '\t')) --p;
  return p > base && p[-1] >= '0' && p[-1] <= '9';
}

}  // namespace

const char* recover(const char* begin, const char* error, const char* end) {
  return skip_to_end(begin, error, end, false);
}

const char* recover_item(const char* begin, const char* error, const char* end) {
  return skip_to_end(begin, error, end, true);
}

const char* report_expectation(diag::Diagnostics& diags, const parse_state& state, const char* where, const char* end,
                               std::string_view which) {
  const char* token = lex::skip_trivia(where, end);
  const diag::Span span = token_span(state, where, end);
  if (which == unterminated_string) {
    // Point at the opening quote, not at the whole rest of the line.
    diags.error(state.span(token, token + 1), codes::unterminated_string, "unterminated string").help =
        "close the string with '\"' on the same line";
    return where;
  }
  if (which == number_too_large) {
    diags.error(span, codes::number_too_large, "number too large");
    return where;
  }
  const std::string expected = readable(which);
  std::string place;
  if (!state.construct_.empty()) place = (which == "';'" ? " after " : " in ") + state.construct_;
  if (state.construct_ == "the claim" && token_text(token, end) == "bits" && follows_number(state.base_, token)) {
    // `p <=8 bits q`: the unit is the relation's own, never written.
    diags.error(span, codes::syntax, "the bits of a relation are written as a bare number: `<=8`, not `<=8 bits`")
        .help = "remove `bits`: `p <=8 q` allows the reduction 8 bits of added communication (docs/language.md §6)";
    return lex::token_end(token, end);
  }
  if (is_reserved_word_at(token, end) && names_a_name(expected)) {
    const std::string word(token_text(token, end));
    diags
        .error(span, codes::reserved_word,
               "`" + word + "` is a reserved word and cannot be used as " + expected + place)
        .help = "reserved words (docs/language.md §2) are never names; rename it, for example `" + word + "-1`";
    return lex::token_end(token, end);
  }
  diag::Diagnostic& d =
      diags.error(span, codes::syntax, "expected " + expected + place + ", found " + lex::describe_token(token, end));
  // `1,2 m` (a decimal comma): the number ends at the comma.
  if (token < end - 1 && *token == ',' && follows_number(state.base_, token) &&
      token + 1 == lex::skip_trivia(token + 1, end) && token[1] >= '0' && token[1] <= '9') {
    const char* first = token;
    while (first > state.base_ && first[-1] >= '0' && first[-1] <= '9') --first;
    const char* last = token + 1;
    while (last < end && *last >= '0' && *last <= '9') ++last;
    d.message += "; did you mean `" + std::string(first, token) + "." + std::string(token + 1, last) + "`?";
    d.help = "decimals are written with a point";
  }
  // `p =< q` and `p => q` read as `=` and a stray `<` or `>`: say what was meant.
  if (token < end && token > state.base_ && token[-1] == '=' && (*token == '<' || *token == '>')) {
    const std::string meant = *token == '<' ? "<=" : ">=";
    d.message += "; did you mean `" + meant + "`?";
    d.help = "the relations are `<=`, `=` and `>=`, each optionally followed by the bits k (docs/language.md §6)";
  }
  return where;
}

bool starts_declaration(const char* token, const char* end) {
  return token >= end || (lex::is_name_start(*token) && lex::is_declaration_keyword(token_text(token, end)));
}

bool starts_protocol_item(const char* token, const char* end) {
  if (token >= end) return false;
  if (*token == '}') return true;
  if (!lex::is_name_start(*token)) return false;
  const std::string_view word = token_text(token, end);
  return word == "agent" || word == "uses" || word == "link" || word == "broadcast" || word == "couple";
}

void report_missing_semicolon(diag::Diagnostics& diags, const parse_state& state, const char* begin, const char* next,
                              const char* end, std::string_view construct) {
  // The last token before `next`, scanned as the lexer sees tokens (comments between are trivia).
  const char* last_begin = nullptr;
  const char* last_end = begin;
  for (const char* p = lex::skip_trivia(begin, end); p < next; p = lex::skip_trivia(p, end)) {
    last_begin = p;
    last_end = lex::token_end(p, end);
    p = last_end;
  }
  auto& d = diags.error(state.span(last_end, last_end), codes::syntax,
                        "expected ';' after " + std::string(construct) + ", found " + lex::describe_token(next, end));
  d.help = last_begin ? "add ';' after `" + std::string(last_begin, last_end) + "`" : std::string("add ';'");
}

std::optional<std::string> report_no_declaration(diag::Diagnostics& diags, const parse_state& state, const char* where,
                                                 const char* end) {
  const char* token = lex::skip_trivia(where, end);
  auto& d = diags.error(token_span(state, where, end), codes::syntax,
                        "expected a declaration, found " + lex::describe_token(token, end));
  const std::string_view word = token < end ? token_text(token, end) : std::string_view();
  d.help = "a declaration starts with resource, robot, skill, protocol, part, scenario, claim or import";
  if (word == "agent" || word == "link" || word == "broadcast" || word == "couple" || word == "uses") {
    d.help = "`" + std::string(word) + "` items go inside `protocol NAME { ... }`";
  } else if (word == "}") {
    d.help = "this '}' closes no block";
  } else if (!word.empty() && lex::is_name_start(word.front())) {
    // A misspelt keyword (`robots`, `skil`): name the one meant.
    if (auto keyword = diag::closest_name(word, declaration_keywords())) {
      d.message += "; did you mean `" + *keyword + "`?";
      return keyword;
    }
  }
  return std::nullopt;
}

void report_too_deep(diag::Diagnostics& diags, const parse_state& state, const char* where, const char* end) {
  diags
      .error(token_span(state, where, end), codes::too_deep,
             "program nested too deeply (the limit is " + std::to_string(max_nesting_depth) + " levels)")
      .help = "split it into named skills";
}

}  // namespace iinv::grammar
