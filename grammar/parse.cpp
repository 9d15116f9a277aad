// The one translation unit that instantiates the X3 rules, and the statement loop around them: parse one
// declaration at a time so a syntax error costs one statement, then recover and go on.
#include "grammar/parse.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "grammar/broken.hpp"
#include "grammar/declaration_words.hpp"
#include "grammar/lexical.hpp"
#include "grammar/recovery.hpp"
#include "grammar/rules_def.hpp"

namespace iinv::grammar {

namespace rules {
BOOST_SPIRIT_INSTANTIATE(declaration_type, iterator_type, context_type)
}  // namespace rules

namespace {

// A statement dropped at `error` keeps what it had declared, so elab reports its uses as nothing more.
void keep_broken(ast::File& result, const parse_state& state, const char* statement, const char* error,
                 const char* end) {
  if (auto broken = broken_declaration(state, statement, error, end)) result.broken.push_back(std::move(*broken));
  if (auto import = broken_import(state, statement, error, end)) result.broken_imports.push_back(std::move(*import));
}

using KindCounts = std::array<std::size_t, Declarations::kinds>;

// The kind of a statement from its first word, and its third for `protocol NAME {` against
// `protocol NAME = BASE with ...`.
std::optional<std::size_t> statement_kind(std::string_view keyword, std::string_view third) {
  const DeclarationWord* w = declaration_word(keyword);
  if (!w) return std::nullopt;
  if (keyword == "protocol" && third == "=") return Declarations::index_of<ast::ProtocolAlias>();
  return w->kind;
}

// How many declarations of each kind a text holds, for reserving their lists: a ';' or a '}' at the top
// level ends one, and its first word says its kind. Comments and strings are skipped by the lexer; an
// unbalanced or misspelt text only makes the counts wrong, which costs a re-growth, not an error.
KindCounts count_statements(const char* p, const char* end) {
  KindCounts counts{};
  int depth = 0;
  int words = 0;  // of the current statement, at the top level
  std::string_view keyword, third;
  while ((p = lex::skip_trivia(p, end)) != end) {
    const char* const next = lex::token_end(p, end);
    const std::string_view token(p, static_cast<std::size_t>(next - p));
    if (depth == 0) {
      if (words == 0) keyword = token;
      if (words == 2) third = token;
      ++words;
    }
    bool ended = false;
    if (token.size() == 1) {
      if (*p == '{') ++depth;
      if (*p == '}' && depth > 0 && --depth == 0) ended = true;
      if (*p == ';' && depth == 0) ended = true;
    }
    if (ended) {
      if (auto kind = statement_kind(keyword, words > 2 ? third : std::string_view{})) ++counts[*kind];
      words = 0;
    }
    p = next;
  }
  return counts;
}

}  // namespace

ast::File parse(const diag::SourceManager& sources, diag::FileId file, diag::Diagnostics& diags) {
  const std::string& text = sources.file(file).text();
  const char* const begin = text.data();
  const char* const end = begin + text.size();

  ast::File result;
  result.file = file;
  result.declarations.reserve(count_statements(begin, end));
  parse_state state;
  state.base_ = begin;
  state.file_ = file;
  state.diags_ = &diags;
  state.stack_base_ = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));

  const char* it = begin;
  while ((it = lex::skip_trivia(it, end)) != end) {
    if (state.errors_ >= max_errors_per_file) {
      diags.error(state.span(it, lex::token_end(it, end)), codes::too_many_errors,
                  "too many syntax errors; the rest of the file is not read");
      break;
    }
    const char* const statement = it;
    state.statement_ = statement;
    state.construct_.clear();
    state.depth_ = 0;
    state.broken_agents_.clear();
    try {
      ast::Declaration declaration;
      const auto parser = x3::with<state_tag>(state)[grammar::declaration()];
      if (x3::phrase_parse(it, end, parser, prim::trivia, declaration)) {
        if (auto* protocol = std::get_if<ast::ProtocolDecl>(&declaration)) {
          protocol->broken_agents = std::move(state.broken_agents_);
        }
        result.declarations.push_back(std::move(declaration));
        continue;
      }
      if (auto meant = report_no_declaration(diags, state, statement, end)) {
        if (auto broken = misspelt_declaration(state, statement, end, *meant))
          result.broken.push_back(std::move(*broken));
      }
      it = recover(statement, statement, end);
    } catch (const x3::expectation_failure<iterator_type>& failure) {
      keep_broken(result, state, statement, failure.where(), end);
      it = recover(statement, report_expectation(diags, state, failure.where(), end, failure.which()), end);
    } catch (const nesting_too_deep& too_deep) {
      keep_broken(result, state, statement, too_deep.where, end);
      report_too_deep(diags, state, too_deep.where, end);
      it = recover(statement, too_deep.where, end);
    }
    ++state.errors_;
  }
  return result;
}

}  // namespace iinv::grammar
