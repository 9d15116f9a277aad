// Recovering the names a failed statement had read. Tokens are scanned as the lexer sees them; a token
// counts as read only if it ends at or before the error, which is where the parser stopped.
#include "grammar/broken.hpp"

#include <string_view>

#include "grammar/declaration_words.hpp"
#include "grammar/lexical.hpp"

namespace iinv::grammar {

namespace {

struct token {
  const char* begin;
  const char* end;
  std::string_view text() const { return {begin, static_cast<std::size_t>(end - begin)}; }
};

token next_token(const char* p, const char* end) {
  const char* begin = lex::skip_trivia(p, end);
  return {begin, lex::token_end(begin, end)};
}

// A name the grammar's name primitive accepts: an identifier that is no reserved word.
bool is_name(const token& t, const char* end) {
  return t.begin < end && lex::is_name_start(*t.begin) && !lex::is_keyword(t.text());
}

// `claim` declares nothing; `import` is broken_import's.
std::optional<ast::BrokenDecl::Kind> declared_kind(std::string_view keyword) {
  const DeclarationWord* w = declaration_word(keyword);
  return w ? w->declares : std::nullopt;
}

}  // namespace

std::optional<ast::BrokenDecl> broken_declaration(const parse_state& state, const char* begin, const char* error,
                                                  const char* end) {
  const token keyword = next_token(begin, end);
  const auto kind = declared_kind(keyword.text());
  if (!kind) return std::nullopt;
  const token name = next_token(keyword.end, end);
  if (!is_name(name, end) || name.end > error) return std::nullopt;
  ast::BrokenDecl out;
  out.kind = *kind;
  out.name = {std::string(name.text()), state.span(name.begin, name.end)};
  out.span = state.span(keyword.begin, error < name.end ? name.end : error);
  return out;
}

std::optional<ast::BrokenDecl> misspelt_declaration(const parse_state& state, const char* begin, const char* end,
                                                    std::string_view meant) {
  const auto kind = declared_kind(meant);
  if (!kind) return std::nullopt;
  const token keyword = next_token(begin, end);
  const token name = next_token(keyword.end, end);
  if (!is_name(name, end)) return std::nullopt;
  ast::BrokenDecl out;
  out.kind = *kind;
  out.name = {std::string(name.text()), state.span(name.begin, name.end)};
  out.span = state.span(keyword.begin, name.end);
  return out;
}

std::optional<ast::Import> broken_import(const parse_state& state, const char* begin, const char* error,
                                         const char* end) {
  const token keyword = next_token(begin, end);
  if (keyword.text() != "import") return std::nullopt;
  const token path = next_token(keyword.end, end);
  // A whole string: its closing quote is part of the token (an unterminated one stops at the line's end).
  if (path.end - path.begin < 2 || *path.begin != '"' || path.end[-1] != '"' || path.end > error) {
    return std::nullopt;
  }
  ast::Import out;
  out.path = std::string(path.begin + 1, path.end - 1);
  out.path_span = state.span(path.begin, path.end);
  out.span = state.span(keyword.begin, error);
  return out;
}

std::vector<ast::Name> broken_agents(const parse_state& state, const char* begin, const char* error, const char* end) {
  std::vector<ast::Name> out;
  token t = next_token(begin, end);
  if (t.text() != "agent") return out;
  // `agent NAME [ '[' COUNT ']' ] (, NAME [ '[' COUNT ']' ])* : ...`: names up to the ':' or the error.
  for (t = next_token(t.end, end); is_name(t, end) && t.end <= error; t = next_token(t.end, end)) {
    out.push_back({std::string(t.text()), state.span(t.begin, t.end)});
    t = next_token(t.end, end);
    if (t.text() == "[") {
      while (t.begin < end && t.end <= error && t.text() != "]") t = next_token(t.end, end);
      t = next_token(t.end, end);
    }
    if (t.text() != ",") break;
  }
  return out;
}

}  // namespace iinv::grammar
