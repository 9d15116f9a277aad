#pragma once
/// X3 directives of the grammar: `span_of[]` (where a token was), `annotated[]` (a rule's span),
/// `nested[]` (bounded recursion), `recovering[]` (per-item error recovery) and `named()` (readable
/// names for expectation failures).
#include <boost/spirit/home/x3.hpp>
#include <cstdint>
#include <string>

#include "grammar/broken.hpp"
#include "grammar/primitives.hpp"
#include "grammar/recovery.hpp"
#include "grammar/state.hpp"

namespace iinv::grammar::prim {

/// `span_of[p]`: matches p and yields the Span it covered (for operators and keywords we must point at).
template <typename Subject>
struct span_directive : x3::unary_parser<Subject, span_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, span_directive<Subject>>;
  using attribute_type = diag::Span;
  static const bool has_attribute = true;
  static const bool handles_container = false;
  constexpr explicit span_directive(const Subject& inner) : base_type(inner) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext& rcontext, Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* begin = first;
    if (!this->subject.parse(first, last, context, rcontext, x3::unused)) return false;
    x3::traits::move_to(state(context).span(begin, first), attr);
    return true;
  }
};

struct span_gen {
  template <typename Subject>
  constexpr span_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      const Subject& subject) const {
    return span_directive<typename x3::extension::as_parser<Subject>::value_type>(x3::as_parser(subject));
  }
};

/// `annotated[p]` around a rule's whole definition: sets the span of the rule's value (`_val`) to the text
/// the rule matched. (X3's on_success cannot: rules built by semantic actions hand it no attribute.)
template <typename Subject>
struct annotated_directive : x3::unary_parser<Subject, annotated_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, annotated_directive<Subject>>;
  static const bool is_pass_through_unary = true;
  static const bool handles_container = Subject::handles_container;
  constexpr explicit annotated_directive(const Subject& inner) : base_type(inner) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext& rcontext, Attribute& attr) const {
    x3::skip_over(first, last, context);
    const char* begin = first;
    if (!this->subject.parse(first, last, context, rcontext, attr)) return false;
    rcontext.span = state(context).span(begin, first);
    return true;
  }
};

struct annotated_gen {
  template <typename Subject>
  constexpr annotated_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      const Subject& subject) const {
    return annotated_directive<typename x3::extension::as_parser<Subject>::value_type>(x3::as_parser(subject));
  }
};

/// `nested[p]`: p one level deeper; past max_nesting_depth it throws nesting_too_deep instead of recursing.
template <typename Subject>
struct nested_directive : x3::unary_parser<Subject, nested_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, nested_directive<Subject>>;
  static const bool is_pass_through_unary = true;
  static const bool handles_container = Subject::handles_container;
  constexpr explicit nested_directive(const Subject& inner) : base_type(inner) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext& rcontext, Attribute& attr) const {
    parse_state& st = state(context);
    if (st.too_deep(reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0)))) {
      x3::skip_over(first, last, context);
      throw nesting_too_deep{first};
    }
    struct depth_guard {
      int& depth;
      explicit depth_guard(int& d) : depth(d) { ++depth; }
      ~depth_guard() { --depth; }
      depth_guard(const depth_guard&) = delete;
      depth_guard& operator=(const depth_guard&) = delete;
    } guard(st.depth_);
    return this->subject.parse(first, last, context, rcontext, attr);
  }
};

struct nested_gen {
  template <typename Subject>
  constexpr nested_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      const Subject& subject) const {
    return nested_directive<typename x3::extension::as_parser<Subject>::value_type>(x3::as_parser(subject));
  }
};

/// `recovering[item]` for the items of a block: a syntax error inside one item is reported, the item is
/// skipped (recover_item) and the block goes on, so one bad `agent` line keeps the rest of its protocol.
template <typename Subject>
struct recovering_directive : x3::unary_parser<Subject, recovering_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, recovering_directive<Subject>>;
  static const bool is_pass_through_unary = true;
  static const bool handles_container = Subject::handles_container;
  constexpr explicit recovering_directive(const Subject& inner) : base_type(inner) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext& rcontext, Attribute& attr) const {
    x3::skip_over(first, last, context);
    const It start = first;
    parse_state& st = state(context);
    if (st.diags_ == nullptr || st.errors_ + 1 >= max_errors_per_file) {
      return this->subject.parse(first, last, context, rcontext, attr);
    }
    try {
      return this->subject.parse(first, last, context, rcontext, attr);
    } catch (const x3::expectation_failure<It>& failure) {
      note_broken_agents(st, start, failure.where(), last);
      first = recover_item(start, report_expectation(*st.diags_, st, failure.where(), last, failure.which()), last);
    } catch (const nesting_too_deep& too_deep) {
      note_broken_agents(st, start, too_deep.where, last);
      report_too_deep(*st.diags_, st, too_deep.where, last);
      first = recover_item(start, too_deep.where, last);
    }
    st.construct_.clear();
    ++st.errors_;
    return first != start;  // no progress would loop the enclosing `*`; let the block report instead
  }

 private:
  // A dropped agent item's names stay declared in its protocol (parse() moves them there), so links and
  // couplings that name them raise no "unknown agent" errors after the real one.
  static void note_broken_agents(parse_state& st, const char* item, const char* error, const char* last) {
    for (ast::Name& n : broken_agents(st, item, error, last)) st.broken_agents_.push_back(std::move(n));
  }
};

struct recovering_gen {
  template <typename Subject>
  constexpr recovering_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      const Subject& subject) const {
    return recovering_directive<typename x3::extension::as_parser<Subject>::value_type>(x3::as_parser(subject));
  }
};

/// `named(p, "text")`: p, with the readable name expectation failures report for it.
template <typename Subject>
struct named_directive : x3::unary_parser<Subject, named_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, named_directive<Subject>>;
  static const bool is_pass_through_unary = true;
  static const bool handles_container = Subject::handles_container;
  constexpr named_directive(const Subject& inner, const char* readable) : base_type(inner), name_(readable) {}
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext& rcontext, Attribute& attr) const {
    return this->subject.parse(first, last, context, rcontext, attr);
  }
  const char* name_;
};

template <typename Subject>
constexpr named_directive<typename x3::extension::as_parser<Subject>::value_type> named(const Subject& subject,
                                                                                        const char* readable) {
  return named_directive<typename x3::extension::as_parser<Subject>::value_type>(x3::as_parser(subject), readable);
}

/// `terminator<Construct, Follows>()`: the `;` that ends a statement. When it is missing but the next
/// token can only begin what follows (`Follows`: a declaration keyword, or a protocol item), the statement
/// is complete but for it: the `;` is reported where it belongs and the statement is kept, so its name is
/// declared and later uses of it raise no errors. Otherwise it fails, and `>` reports "expected ';'".
template <typename Construct, bool (*Follows)(const char*, const char*)>
struct terminator_parser : x3::parser<terminator_parser<Construct, Follows>> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, const It& last, const Context& context, RContext&, Attribute&) const {
    const char* token = lex::skip_trivia(first, last);
    if (token != last && *token == ';') {
      first = token + 1;
      return true;
    }
    parse_state& st = state(context);
    if (st.diags_ == nullptr || st.statement_ == nullptr || !Follows(token, last)) return false;
    report_missing_semicolon(*st.diags_, st, st.statement_, token, last, Construct::construct_name);
    ++st.errors_;
    return true;
  }
};

template <typename Construct, bool (*Follows)(const char*, const char*)>
constexpr terminator_parser<Construct, Follows> terminator() {
  return {};
}

inline constexpr span_gen span_of{};
inline constexpr nested_gen nested{};
inline constexpr annotated_gen annotated{};
inline constexpr recovering_gen recovering{};

}  // namespace iinv::grammar::prim

namespace boost::spirit::x3 {

template <typename Construct, bool (*Follows)(const char*, const char*)>
struct get_info<iinv::grammar::prim::terminator_parser<Construct, Follows>> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::terminator_parser<Construct, Follows>&) const { return "';'"; }
};
template <typename Subject>
struct get_info<iinv::grammar::prim::named_directive<Subject>> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::named_directive<Subject>& p) const { return p.name_; }
};
template <typename Subject>
struct get_info<iinv::grammar::prim::nested_directive<Subject>> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::nested_directive<Subject>& p) const { return what(p.subject); }
};
template <typename Subject>
struct get_info<iinv::grammar::prim::annotated_directive<Subject>> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::annotated_directive<Subject>& p) const { return what(p.subject); }
};
template <typename Subject>
struct get_info<iinv::grammar::prim::span_directive<Subject>> {
  using result_type = std::string;
  std::string operator()(const iinv::grammar::prim::span_directive<Subject>& p) const { return what(p.subject); }
};
// A semantic action does not change what the user was expected to write.
template <typename Subject, typename Action>
struct get_info<action<Subject, Action>> {
  using result_type = std::string;
  std::string operator()(const action<Subject, Action>& p) const { return what(p.subject); }
};

}  // namespace boost::spirit::x3
