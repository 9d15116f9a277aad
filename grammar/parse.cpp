// The one translation unit that instantiates the X3 rules, and the statement loop around them: parse one
// declaration at a time so a syntax error costs one statement, then recover and go on.
#include "grammar/parse.hpp"

#include <algorithm>

#include "grammar/lexical.hpp"
#include "grammar/recovery.hpp"
#include "grammar/rules_def.hpp"

namespace iinv::grammar {

namespace rules {
BOOST_SPIRIT_INSTANTIATE(declaration_type, iterator_type, context_type)
}  // namespace rules

ast::File parse(const diag::SourceManager& sources, diag::FileId file, diag::Diagnostics& diags) {
  const std::string& text = sources.file(file).text();
  const char* const begin = text.data();
  const char* const end = begin + text.size();

  ast::File result;
  result.file = file;
  // Every declaration ends in ';' or '}': a bound that saves re-growing (and moving) a large file's list.
  result.declarations.reserve(static_cast<std::size_t>(std::count(begin, end, ';') + std::count(begin, end, '}')));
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
    try {
      ast::Declaration declaration;
      const auto parser = x3::with<state_tag>(state)[grammar::declaration()];
      if (x3::phrase_parse(it, end, parser, prim::trivia, declaration)) {
        result.declarations.push_back(std::move(declaration));
        continue;
      }
      report_no_declaration(diags, state, statement, end);
      it = recover(statement, statement, end);
    } catch (const x3::expectation_failure<iterator_type>& failure) {
      it = recover(statement, report_expectation(diags, state, failure.where(), end, failure.which()), end);
    } catch (const nesting_too_deep& too_deep) {
      report_too_deep(diags, state, too_deep.where, end);
      it = recover(statement, too_deep.where, end);
    }
    ++state.errors_;
  }
  return result;
}

}  // namespace iinv::grammar
