#include "format/layout.hpp"

#include "grammar/lexical.hpp"

namespace iinv::format {

namespace {

constexpr int indent_step = 2;
constexpr int continuation_step = 4;

bool is(const Token& t, std::string_view text) { return t.kind == Token::Kind::symbol && t.text == text; }

// For each `{`, whether its block is laid out on several lines: the source broke a line or wrote a comment
// between the brace and its match. A block the author kept on one line stays on one line.
std::vector<bool> multi_line_blocks(const std::vector<Token>& tokens) {
  std::vector<bool> multi(tokens.size(), false);
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    const bool breaks = t.newlines_before > 0 || t.kind == Token::Kind::comment;
    if (breaks) {
      for (std::size_t o : open) multi[o] = true;
    }
    if (is(t, "{")) {
      open.push_back(i);
    } else if (is(t, "}") && !open.empty()) {
      multi[i] = multi[open.back()];
      open.pop_back();
    }
  }
  return multi;
}

class Layout {
 public:
  Layout(const std::vector<Token>& tokens, const Hints& hints)
      : tokens_(tokens), hints_(hints), multi_(multi_line_blocks(tokens)) {}

  std::vector<Line> run() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (tokens_[i].kind == Token::Kind::comment) {
        place_comment(tokens_[i]);
      } else {
        place_token(i);
      }
    }
    return std::move(lines_);
  }

 private:
  // Spaces between two tokens on one line; 0 also means the two are never split across lines.
  int spacing(const Token& prev, const Token& next) const {
    if (is(next, ";")) return hints_.in_expression(next.begin) ? 1 : 0;
    if (is(next, ",") || is(next, ")") || is(next, "]")) return 0;
    if (is(prev, "(") || is(prev, "[")) return 0;
    if (prev.kind == Token::Kind::word && (is(next, "[") || is(next, "("))) {
      const bool named_call = !grammar::lex::is_keyword(prev.text) &&
                              (hints_.in_expression(next.begin) || hints_.takes_parameter(prev.begin));
      if (is(next, "[") || named_call) return 0;
    }
    if (hints_.in_relation(prev.begin) && hints_.in_relation(next.begin)) return 0;
    return 1;
  }

  int statement_indent() const { return depth_ * indent_step; }

  void open_line(int newlines_before, bool continuation) {
    Line line;
    line.continuation = continuation;
    line.indent = statement_indent() + (continuation ? continuation_step : 0);
    line.blank_before = newlines_before >= 2 && !lines_.empty() && !after_open_brace_;
    lines_.push_back(line);
  }

  void place_comment(const Token& c) {
    if (lines_.empty() || after_comment_ || c.newlines_before > 0) {
      open_line(c.newlines_before, !at_statement_start_);
      lines_.back().comment = c.text;
    } else {
      lines_.back().comment = c.text;
    }
    after_comment_ = true;
    after_open_brace_ = false;
  }

  bool needs_new_line(const Token& t) const {
    if (lines_.empty() || after_comment_) return true;
    if (is(t, "}")) return !blocks_.empty() && blocks_.back();
    if (after_open_brace_) return !blocks_.empty() && blocks_.back();
    if (at_statement_start_) return depth_ == 0 || (blocks_.back() && t.newlines_before > 0);
    return t.newlines_before > 0 && spacing(*prev_, t) > 0;
  }

  void place_token(std::size_t i) {
    const Token& t = tokens_[i];
    const bool closes = is(t, "}") && !blocks_.empty();
    if (closes) --depth_;
    const bool new_line = needs_new_line(t);
    if (closes) blocks_.pop_back();
    if (new_line) {
      // No blank line before a closing brace: the block ends where its last statement does.
      open_line(closes ? 0 : t.newlines_before, !at_statement_start_ && !closes);
    }
    Line& line = lines_.back();
    const int spaces = line.pieces.empty() ? 0 : spacing(*prev_, t);
    if (at_statement_start_ && !closes) ++line.statements_begun;
    line.pieces.push_back(Piece{t.text, spaces});

    after_comment_ = false;
    after_open_brace_ = false;
    if (is(t, "{")) {
      blocks_.push_back(multi_[i]);
      ++depth_;
      at_statement_start_ = true;
      after_open_brace_ = true;
    } else if (closes) {
      // `claim ... { overrides };` ends at its `;`; every other block ends its declaration.
      const bool semicolon_follows = i + 1 < tokens_.size() && is(tokens_[i + 1], ";");
      at_statement_start_ = !semicolon_follows;
    } else {
      at_statement_start_ = is(t, ";") && !hints_.in_expression(t.begin);
    }
    line.ends_statement = at_statement_start_;
    prev_ = &t;
  }

  const std::vector<Token>& tokens_;
  const Hints& hints_;
  std::vector<bool> multi_;
  std::vector<Line> lines_;
  std::vector<bool> blocks_;  // open blocks: whether each is laid out on several lines
  int depth_ = 0;
  const Token* prev_ = nullptr;
  bool at_statement_start_ = true;
  bool after_comment_ = false;
  bool after_open_brace_ = false;
};

}  // namespace

std::vector<Line> lay_out(const std::vector<Token>& tokens, const Hints& hints) { return Layout(tokens, hints).run(); }

}  // namespace iinv::format
