#pragma once
/// Hand-written X3 primitives for the lexical rules (docs/language.md §2): names that refuse keywords,
/// keywords that need a whole identifier, integers, quantities with units, strings.
/// They skip trivia themselves so every span starts at the token, never at the whitespace before it.
#include <boost/spirit/home/x3.hpp>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "ast/names.hpp"
#include "grammar/lexical.hpp"
#include "grammar/state.hpp"

namespace iinv::grammar::prim {

namespace x3 = boost::spirit::x3;

template <typename Context>
parse_state& state(const Context& context) {
  return x3::get<state_tag>(context);
}

/// A non-negative integer and where it was written.
struct spanned_uint {
  std::uint64_t value = 0;
  diag::Span span;
};

/// The skipper: whitespace and `#` comments (ASCII only, so bytes >= 0x80 are never "space").
struct trivia_parser : x3::parser<trivia_parser> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context&, RContext&, Attribute&) const {
    const char* p = lex::skip_trivia(first, last);
    if (p == first) return false;
    first = p;
    return true;
  }
};

/// An identifier that is not a reserved word.
struct name_parser : x3::parser<name_parser> {
  using attribute_type = ast::Name;
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, context);
    if (first == last || !lex::is_name_start(*first)) return false;
    const char* end = lex::scan_identifier(first, last);
    const std::string_view text(first, static_cast<std::size_t>(end - first));
    if (lex::is_keyword(text)) return false;
    ast::Name name{std::string(text), state(context).span(first, end)};
    x3::traits::move_to(std::move(name), attr);
    first = end;
    return true;
  }
};

/// A whole identifier equal to `word_` (so `repeat` matches `repeat` but not `repeat-x`). Also used for
/// contextual words such as `polygon`, which are not reserved.
struct keyword_parser : x3::parser<keyword_parser> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  constexpr explicit keyword_parser(std::string_view word) : word_(word) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext&, Attribute&) const {
    x3::skip_over(first, last, context);
    if (first == last || !lex::is_name_start(*first)) return false;
    const char* end = lex::scan_identifier(first, last);
    if (std::string_view(first, static_cast<std::size_t>(end - first)) != word_) return false;
    first = end;
    return true;
  }
  std::string_view word_;
};

/// A keyword whose occurrence is kept as a Name (`shared`, `exclusive`), so elab can point at repeats.
struct keyword_name_parser : x3::parser<keyword_name_parser> {
  using attribute_type = ast::Name;
  constexpr explicit keyword_name_parser(std::string_view word) : word_(word) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext& rcontext, Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* begin = first;
    if (!keyword_parser(word_).parse(first, last, context, rcontext, x3::unused)) return false;
    x3::traits::move_to(ast::Name{std::string(word_), state(context).span(begin, first)}, attr);
    return true;
  }
  std::string_view word_;
};

/// A non-negative decimal integer; one past 2^64-1 is reported, not wrapped.
struct count_parser : x3::parser<count_parser> {
  using attribute_type = spanned_uint;
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* end = first;
    while (end != last && lex::is_digit(*end)) ++end;
    if (end == first) return false;
    spanned_uint number;
    const auto result = std::from_chars(first, end, number.value);
    if (result.ec != std::errc()) throw x3::expectation_failure<It>(first, number_too_large);
    number.span = state(context).span(first, end);
    x3::traits::move_to(number, attr);
    first = end;
    return true;
  }
};

/// `[+-]DIGITS[.DIGITS][(e|E)[+-]DIGITS] [UNIT]`, converted to SI. No `inf`/`nan`, no leading `.`,
/// and `1..2` is a range, not `1.` followed by `.2`.
struct quantity_parser : x3::parser<quantity_parser> {
  using attribute_type = ast::Quantity;
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* p = first;
    bool negative = false;
    if (p != last && (*p == '+' || *p == '-')) negative = *p++ == '-';
    const char* digits = p;
    while (p != last && lex::is_digit(*p)) ++p;
    if (p == digits) return false;
    if (p + 1 < last && *p == '.' && lex::is_digit(p[1])) {
      for (++p; p != last && lex::is_digit(*p);) ++p;
    }
    if (p != last && (*p == 'e' || *p == 'E')) {
      const char* q = p + 1;
      if (q != last && (*q == '+' || *q == '-')) ++q;
      if (q != last && lex::is_digit(*q)) {
        for (p = q; p != last && lex::is_digit(*p);) ++p;
      }
    }
    ast::Quantity quantity;
    const auto result = std::from_chars(digits, p, quantity.written);
    if (result.ec != std::errc()) throw x3::expectation_failure<It>(first, number_too_large);
    if (negative) quantity.written = -quantity.written;
    quantity.value = quantity.written;
    const char* end = p;
    // A unit is a whole identifier after the number (`58 cm`, `58cm`); anything else is left alone.
    const char* u = lex::skip_trivia(p, last);
    if (u != last && lex::is_name_start(*u)) {
      const char* u_end = lex::scan_identifier(u, last);
      double factor = 1;
      std::string_view unit(u, static_cast<std::size_t>(u_end - u));
      if (lex::unit_factor(unit, factor)) {
        quantity.unit = std::string(unit);
        quantity.value = quantity.written * factor;
        end = u_end;
      }
    }
    quantity.span = state(context).span(first, end);
    x3::traits::move_to(std::move(quantity), attr);
    first = end;
    return true;
  }
};

/// A double-quoted string on one line; the Name holds the text without quotes and spans the quotes.
struct string_parser : x3::parser<string_parser> {
  using attribute_type = ast::Name;
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, context);
    if (first == last || *first != '"') return false;
    const char* p = first + 1;
    while (p != last && *p != '"' && *p != '\n') ++p;
    if (p == last || *p != '"') throw x3::expectation_failure<It>(first, unterminated_string);
    ast::Name text{std::string(first + 1, p), state(context).span(first, p + 1)};
    x3::traits::move_to(std::move(text), attr);
    first = p + 1;
    return true;
  }
};

inline constexpr trivia_parser trivia{};
inline constexpr name_parser name{};
inline constexpr count_parser count{};
inline constexpr quantity_parser quantity{};
inline constexpr string_parser string{};
constexpr keyword_parser kw(std::string_view word) { return keyword_parser(word); }
constexpr keyword_name_parser kw_name(std::string_view word) { return keyword_name_parser(word); }

}  // namespace iinv::grammar::prim

// Readable names for expectation failures ("expected `then`", "expected a number").
namespace boost::spirit::x3 {

template <>
struct get_info<iinv::grammar::prim::keyword_parser> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::keyword_parser& p) const {
    return "`" + std::string(p.word_) + "`";
  }
};
template <>
struct get_info<iinv::grammar::prim::keyword_name_parser> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::keyword_name_parser& p) const {
    return "`" + std::string(p.word_) + "`";
  }
};
template <>
struct get_info<iinv::grammar::prim::name_parser> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::name_parser&) const { return "a name"; }
};
template <>
struct get_info<iinv::grammar::prim::count_parser> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::count_parser&) const { return "a whole number"; }
};
template <>
struct get_info<iinv::grammar::prim::quantity_parser> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::quantity_parser&) const { return "a number"; }
};
template <>
struct get_info<iinv::grammar::prim::string_parser> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::string_parser&) const { return "a string in double quotes"; }
};
}  // namespace boost::spirit::x3
