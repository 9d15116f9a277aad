#pragma once
/// Definitions of the spec grammar (docs/language.md §2-§4, §6). Included by parse.cpp only.
///
/// Conventions: `>` (expectation) only where the parse is committed, i.e. after a keyword or after a token
/// that can only continue one construct; never after a `;` that may end a statement. Every operand of `>`
/// is a named rule, a literal, a keyword or `named(...)`, so failures read as "expected a resource kind".
#include <boost/spirit/home/x3.hpp>

#include "grammar/actions.hpp"
#include "grammar/directives.hpp"
#include "grammar/primitives.hpp"
#include "grammar/rules.hpp"

// The rules are laid out as a grammar (alternatives under each other, one construct a line), which
// clang-format would reflow into expressions.
// clang-format off
namespace iinv::grammar {

namespace rules {

using namespace actions;
using prim::kw;
using prim::annotated;
using prim::named;
using prim::nested;
using prim::recovering;
using prim::span_of;
using x3::lit;

/// Records the innermost statement or item an expectation failure passed through, for the message
/// ("expected ';' after the robot declaration").
template <typename Derived>
struct construct {
  template <typename It, typename Exception, typename Context>
  x3::error_handler_result on_error(It&, const It&, const Exception&, const Context& context) const {
    parse_state& st = prim::state(context);
    if (st.construct_.empty()) st.construct_ = Derived::construct_name;
    return x3::error_handler_result::rethrow;
  }
};

#define IINV_CONSTRUCT(id, text)                                   \
  struct id : construct<id> {                                   \
    static constexpr const char* construct_name = text;            \
  }

// Internal attribute of `protocol NAME ...`: a block or an alias, told apart after the name.
struct protocol_parts {
  ast::Name name;
  bool alias = false;
  ast::ProtocolDecl block;
  ast::ProtocolAlias alias_form;
  ast::Span span;
};

// ---- names: one rule per role, so a failure names what was expected -------------------------------
struct resource_name_class;
struct kind_name_class;
struct robot_name_class;
struct skill_name_class;
struct label_name_class;
struct protocol_name_class;
struct agent_name_class;
struct side_name_class;
struct predicate_name_class;
struct scenario_name_class;
struct part_name_class;
struct key_name_class;
struct object_name_class;
struct value_name_class;
const x3::rule<resource_name_class, ast::Name> resource_name = "a resource name";
const x3::rule<kind_name_class, ast::Name> kind_name = "a resource kind";
const x3::rule<robot_name_class, ast::Name> robot_name = "a robot name";
const x3::rule<skill_name_class, ast::Name> skill_name = "a skill name";
const x3::rule<label_name_class, ast::Name> label_name = "a label";
const x3::rule<protocol_name_class, ast::Name> protocol_name = "a protocol name";
const x3::rule<agent_name_class, ast::Name> agent_name = "an agent name";
const x3::rule<side_name_class, ast::Name> side_name = "a skill or protocol name";
const x3::rule<predicate_name_class, ast::Name> predicate_name = "a predicate name";
const x3::rule<scenario_name_class, ast::Name> scenario_name = "a scenario name";
const x3::rule<part_name_class, ast::Name> part_name = "a part name";
const x3::rule<key_name_class, ast::Name> key_name = "a scenario key";
const x3::rule<object_name_class, ast::Name> object_name = "an object name";
const x3::rule<value_name_class, ast::Name> value_name = "a value";

const auto resource_name_def = prim::name;
const auto kind_name_def = prim::name;
const auto robot_name_def = prim::name;
const auto skill_name_def = prim::name;
const auto label_name_def = prim::name;
const auto protocol_name_def = prim::name;
const auto agent_name_def = prim::name;
const auto side_name_def = prim::name;
const auto predicate_name_def = prim::name;
const auto scenario_name_def = prim::name;
const auto part_name_def = prim::name;
const auto key_name_def = prim::name;
const auto object_name_def = prim::name;
const auto value_name_def = prim::name;

// ---- lists ---------------------------------------------------------------------------------------------
struct counted_name_class {};
struct counted_list_class;
struct resource_list_class;
struct agent_list_class;
const x3::rule<counted_name_class, ast::CountedName> counted_name = "a resource name";
const x3::rule<counted_list_class, std::vector<ast::CountedName>> counted_list = "a resource name";
const x3::rule<resource_list_class, std::vector<ast::Name>> resource_list = "a resource name";
const x3::rule<agent_list_class, std::vector<ast::Name>> agent_list = "an agent name";

const auto set_count = [](auto& ctx) {
  x3::_val(ctx).count = x3::_attr(ctx).value;
  x3::_val(ctx).count_written = true;
};
const auto counted_name_def = annotated[-prim::count[set_count] > resource_name[assign(&ast::CountedName::name)]];
const auto counted_list_def = counted_name[push_val] >> *(',' > counted_name[push_val]);
const auto resource_list_def = resource_name[push_val] >> *(',' > resource_name[push_val]);
const auto agent_list_def = agent_name[push_val] >> *(',' > agent_name[push_val]);

// ---- programs (§4) ---------------------------------------------------------------------------------------
struct expr_class {};
struct par_class {};
struct post_class {};
struct pre_class {};
struct atom_class {};
struct condition_class {};
struct conjunction_class;
struct condition_term_class;
const x3::rule<expr_class, ast::Expr> expr = "a program";
const x3::rule<par_class, ast::Expr> par = "a program";
const x3::rule<post_class, ast::Expr> post = "a program";
const x3::rule<pre_class, ast::Expr> pre = "a program";
const x3::rule<atom_class, ast::Expr> atom = "a program";
const x3::rule<condition_class, ast::Condition> condition = "a condition";
const x3::rule<conjunction_class, std::vector<ast::ConditionTerm>> conjunction = "a condition";
const x3::rule<condition_term_class, ast::ConditionTerm> condition_term = "a predicate name";

// What may follow a `;` inside a program; anything else (a statement keyword, `}`) ends the statement.
const auto program_start = lit('(') | kw("repeat") | kw("if") | kw("skip") | prim::name;

const auto expr_def = annotated[par[set_val] >> *((lit(';') >> &program_start) > par[extend_nary<ast::ExprKind::sequence>{}])];
const auto par_def = annotated[post[set_val] >> *(lit('|') > post[extend_nary<ast::ExprKind::parallel>{}])];
const auto post_def = annotated[pre[set_val] >> -(kw("until") > condition[wrap_until])];
const auto pre_def = annotated[(kw("repeat") > nested[pre][make_repeat]) |
                     (kw("if") > condition[start_if] > kw("then") > nested[pre][push_child] >
                      -(kw("else") > nested[pre][push_child])) |
                     atom[set_val]];
const auto atom_def = annotated[(skill_name[make_skill] >> -(lit('(') > label_name[assign(&ast::Expr::label)] > ')')) |
                      (lit('(') > nested[expr][set_val] > ')') | kw("skip")[make_skip]];

const auto set_negated = [](auto& ctx) { x3::_val(ctx).negated = true; };
const auto condition_def = annotated[conjunction[append(&ast::Condition::any_of_all)] >>
                           *(kw("or") > conjunction[append(&ast::Condition::any_of_all)])];
const auto conjunction_def = condition_term[push_val] >> *(kw("and") > condition_term[push_val]);
const auto condition_term_def = -kw("not")[set_negated] > predicate_name[assign(&ast::ConditionTerm::predicate)];

// ---- declarations (§3) ------------------------------------------------------------------------------------
IINV_CONSTRUCT(import_decl_class, "the import");
IINV_CONSTRUCT(resource_decl_class, "the resource declaration");
IINV_CONSTRUCT(robot_decl_class, "the robot declaration");
IINV_CONSTRUCT(skill_decl_class, "the skill declaration");
IINV_CONSTRUCT(protocol_decl_class, "the protocol declaration");
IINV_CONSTRUCT(part_decl_class, "the part declaration");
IINV_CONSTRUCT(scenario_decl_class, "the scenario declaration");
IINV_CONSTRUCT(claim_decl_class, "the claim");
IINV_CONSTRUCT(agent_item_class, "the agent item");
IINV_CONSTRUCT(uses_item_class, "the uses item");
IINV_CONSTRUCT(link_item_class, "the link");
IINV_CONSTRUCT(broadcast_item_class, "the broadcast");
IINV_CONSTRUCT(couple_item_class, "the couple item");
IINV_CONSTRUCT(scenario_entry_class, "the scenario entry");
// The `;` ending a declaration or a protocol item: see prim::terminator_parser.
template <typename Construct>
constexpr auto end_of = prim::terminator<Construct, &starts_declaration>();
template <typename Construct>
constexpr auto end_of_item = prim::terminator<Construct, &starts_protocol_item>();

struct agent_decl_name_class {};
struct link_first_segment_class {};
struct link_segment_class {};
struct scenario_value_class {};
struct point_class;
struct rebind_class;
struct protocol_item_class;

const x3::rule<import_decl_class, ast::Import> import_decl = "an import";
const x3::rule<resource_decl_class, ast::ResourceDecl> resource_decl = "a resource declaration";
const x3::rule<robot_decl_class, ast::RobotDecl> robot_decl = "a robot declaration";
const x3::rule<skill_decl_class, ast::SkillDecl> skill_decl = "a skill declaration";
const x3::rule<protocol_decl_class, protocol_parts> protocol_decl = "a protocol declaration";
const x3::rule<part_decl_class, ast::PartDecl> part_decl = "a part declaration";
const x3::rule<scenario_decl_class, ast::ScenarioDecl> scenario_decl = "a scenario declaration";
const x3::rule<claim_decl_class, ast::ClaimDecl> claim_decl = "a claim";
const x3::rule<agent_item_class, ast::AgentItem> agent_item = "an agent item";
const x3::rule<uses_item_class, ast::UsesItem> uses_item = "a uses item";
const x3::rule<link_item_class, ast::LinkItem> link_item = "a link";
const x3::rule<broadcast_item_class, ast::BroadcastItem> broadcast_item = "a broadcast";
const x3::rule<couple_item_class, ast::CoupleItem> couple_item = "a couple item";
const x3::rule<scenario_entry_class, ast::ScenarioEntry> scenario_entry = "a scenario entry";
const x3::rule<agent_decl_name_class, ast::AgentName> agent_decl_name = "an agent name";
const x3::rule<link_first_segment_class, ast::LinkSegment> link_first_segment = "an agent name";
const x3::rule<link_segment_class, ast::LinkSegment> link_segment = "an agent name";
const x3::rule<scenario_value_class, ast::ScenarioValue> scenario_value = "a value";
const x3::rule<point_class, ast::Point> point = "a point `(X, Y)`";
const x3::rule<rebind_class, std::pair<ast::Name, ast::Name>> rebind = "an agent re-binding `AGENT : ROBOT`";
const x3::rule<protocol_item_class, ast::ProtocolItem> protocol_item = "a protocol item";
const declaration_type declaration = "a declaration";

const auto set_path = [](auto& ctx) {
  x3::_val(ctx).path = std::move(x3::_attr(ctx).text);
  x3::_val(ctx).path_span = x3::_attr(ctx).span;
};
const auto import_decl_def = annotated[kw("import") > prim::string[set_path] > end_of<import_decl_class>];

const auto resource_attribute = prim::kw_name("shared")[append(&ast::ResourceDecl::sharing)] |
                                prim::kw_name("exclusive")[append(&ast::ResourceDecl::sharing)] |
                                (kw("bits") > prim::count[append_number(&ast::ResourceDecl::bits)]) |
                                (kw("cost") > prim::count[append_number(&ast::ResourceDecl::cost)]) |
                                (kw("provides") > resource_list[append(&ast::ResourceDecl::provides)]) |
                                (kw("realizes") > skill_name[append(&ast::ResourceDecl::realizes)]);
const auto resource_decl_def = annotated[kw("resource") > resource_name[assign(&ast::ResourceDecl::name)] > ':' >
                               kind_name[assign(&ast::ResourceDecl::kind)] > *resource_attribute > end_of<resource_decl_class>];

const auto robot_decl_def = annotated[kw("robot") > robot_name[assign(&ast::RobotDecl::name)] > kw("has") >
                            counted_list[assign(&ast::RobotDecl::inventory)] > end_of<robot_decl_class>];

const auto set_body = [](auto& ctx) {
  x3::_val(ctx).composite = true;
  x3::_val(ctx).body = std::move(x3::_attr(ctx));
};
const auto skill_decl_def = annotated[kw("skill") > skill_name[assign(&ast::SkillDecl::name)] >
    -(lit('(') > label_name[assign(&ast::SkillDecl::parameter)] > ')') >
    named((kw("uses") > counted_list[assign(&ast::SkillDecl::uses)]) | (lit('=') > expr[set_body]),
          "`uses` or '='") >
    end_of<skill_decl_class>];

// Protocol items.
const auto set_array_size = [](auto& ctx) { x3::_val(ctx).array_size = x3::_attr(ctx).value; };
const auto agent_decl_name_def = annotated[agent_name[assign(&ast::AgentName::name)] >> -(lit('[') > prim::count[set_array_size] > ']')];
const auto agent_item_def = annotated[kw("agent") > agent_decl_name[append(&ast::AgentItem::names)] >
                            *(',' > agent_decl_name[append(&ast::AgentItem::names)]) > ':' >
                            robot_name[assign(&ast::AgentItem::robot)] > kw("runs") >
                            expr[assign(&ast::AgentItem::program)] > end_of_item<agent_item_class>];
const auto uses_item_def = annotated[kw("uses") > counted_list[assign(&ast::UsesItem::resources)] > end_of_item<uses_item_class>];

const auto set_both_ways = [](auto& ctx) { x3::_val(ctx).both_ways = true; };
const auto arrow = named(lit("<->")[set_both_ways] | lit("->"), "'->' or '<->'");
const auto link_first_segment_def = annotated[agent_name[assign(&ast::LinkSegment::from)] > arrow > agent_name[append(&ast::LinkSegment::to)]];
const auto link_segment_def = annotated[(agent_name[assign(&ast::LinkSegment::from)] >> arrow) > agent_name[append(&ast::LinkSegment::to)]];
// `link a -> b, c`: a bare name after a comma is one more target of the segment before it.
const auto add_link_target = [](auto& ctx) {
  ast::LinkSegment& segment = x3::_val(ctx).segments.back();
  segment.span.end = x3::_attr(ctx).span.end;
  segment.to.push_back(std::move(x3::_attr(ctx)));
};
const auto set_bits = [](auto& ctx) { x3::_val(ctx).bits = x3::_attr(ctx).value; };
const auto link_item_def = annotated[kw("link") > link_first_segment[append(&ast::LinkItem::segments)] >
    *(',' > named(link_segment[append(&ast::LinkItem::segments)] | agent_name[add_link_target], "an agent name")) >
    ':' > label_name[assign(&ast::LinkItem::label)] > -(kw("bits") > prim::count[set_bits]) > end_of_item<link_item_class>];
const auto broadcast_item_def = annotated[kw("broadcast") > agent_name[assign(&ast::BroadcastItem::from)] > lit("->") >
                                agent_list[assign(&ast::BroadcastItem::to)] > ':' >
                                label_name[assign(&ast::BroadcastItem::label)] >
                                -(kw("bits") > prim::count[set_bits]) > end_of_item<broadcast_item_class>];
const auto couple_item_def = annotated[kw("couple") > agent_list[assign(&ast::CoupleItem::agents)] > kw("through") >
                             object_name[assign(&ast::CoupleItem::object)] > end_of_item<couple_item_class>];
const auto protocol_item_def = agent_item[set_val] | uses_item[set_val] | link_item[set_val] |
                               broadcast_item[set_val] | couple_item[set_val];

const auto rebind_def = agent_name[assign(&std::pair<ast::Name, ast::Name>::first)] > ':' >
                        robot_name[assign(&std::pair<ast::Name, ast::Name>::second)];
const auto push_item = [](auto& ctx) { x3::_val(ctx).block.items.push_back(std::move(x3::_attr(ctx))); };
const auto set_base = [](auto& ctx) {
  x3::_val(ctx).alias = true;
  x3::_val(ctx).alias_form.base = std::move(x3::_attr(ctx));
};
const auto push_rebind = [](auto& ctx) {
  x3::_val(ctx).alias_form.rebinds.push_back(std::move(x3::_attr(ctx)));
};
const auto protocol_block = lit('{') > *recovering[protocol_item[push_item]] >
                            named(lit('}'), "a protocol item (agent, uses, link, broadcast, couple) or '}'");
const auto protocol_alias = lit('=') > protocol_name[set_base] > kw("with") > rebind[push_rebind] >
                            *(',' > rebind[push_rebind]) > end_of<protocol_decl_class>;
const auto protocol_decl_def = annotated[kw("protocol") > protocol_name[assign(&protocol_parts::name)] >
                               named(protocol_block | protocol_alias, "'{' or '='")];

// Parts and scenarios.
const auto point_def = lit('(') > prim::quantity[assign(&ast::Point::x)] > ',' >
                       prim::quantity[assign(&ast::Point::y)] > ')';
const auto part_decl_def = annotated[kw("part") > part_name[assign(&ast::PartDecl::name)] > '{' > kw("polygon") >
                           point[append(&ast::PartDecl::polygon)] >
                           *(',' > point[append(&ast::PartDecl::polygon)]) > ';' > '}'];

const auto set_number = [](auto& ctx) {
  x3::_val(ctx).kind = ast::ScenarioValue::Kind::number;
  x3::_val(ctx).low = std::move(x3::_attr(ctx));
};
// `1 .. 5 cm` reads as both ends in cm (as people write ranges); a unit on the low end is kept as written.
const auto set_high = [](auto& ctx) {
  ast::ScenarioValue& value = x3::_val(ctx);
  value.kind = ast::ScenarioValue::Kind::range;
  value.high = std::move(x3::_attr(ctx));
  double factor = 1;
  if (value.low.unit.empty() && lex::unit_factor(value.high.unit, factor)) {
    value.low.unit = value.high.unit;
    value.low.value = value.low.written * factor;
  }
};
const auto set_string = [](auto& ctx) {
  x3::_val(ctx).kind = ast::ScenarioValue::Kind::string;
  x3::_val(ctx).name = std::move(x3::_attr(ctx));
};
const auto set_bare_name = [](auto& ctx) {
  x3::_val(ctx).kind = ast::ScenarioValue::Kind::name;
  x3::_val(ctx).name = std::move(x3::_attr(ctx));
};
const auto scenario_value_def = annotated[(prim::quantity[set_number] >> -(lit("..") > prim::quantity[set_high])) |
                                prim::string[set_string] | value_name[set_bare_name]];
const auto scenario_entry_def = annotated[key_name[assign(&ast::ScenarioEntry::key)] >
                                scenario_value[append(&ast::ScenarioEntry::values)] >
                                *scenario_value[append(&ast::ScenarioEntry::values)] > ';'];
const auto scenario_end = named(lit('}'), "a scenario entry `KEY VALUE;` or '}'");
const auto scenario_decl_def = annotated[kw("scenario") > scenario_name[assign(&ast::ScenarioDecl::name)] > '{' >
                               *recovering[scenario_entry[append(&ast::ScenarioDecl::entries)]] > scenario_end];

// Claims (§6).
template <calc::Relation R>
constexpr auto set_relation = [](auto& ctx) {
  x3::_val(ctx).relation = R;
  x3::_val(ctx).relation_span = x3::_attr(ctx);
};
const auto set_claim_bits = [](auto& ctx) {
  x3::_val(ctx).bits = x3::_attr(ctx).value;
  x3::_val(ctx).relation_span.end = x3::_attr(ctx).span.end;
};
const auto begin_additions = [](auto& ctx) { x3::_val(ctx).additions_span = x3::_attr(ctx); };
const auto set_additions = [](auto& ctx) {
  x3::_val(ctx).additions = std::move(x3::_attr(ctx));
  x3::_val(ctx).additions_span.end = x3::_val(ctx).additions.back().span.end;
};
const auto set_minimal = [](auto& ctx) {
  x3::_val(ctx).minimal = true;
  x3::_val(ctx).minimal_span = x3::_attr(ctx);
};
const auto set_simulation = [](auto& ctx) {
  x3::_val(ctx).by_simulation = true;
  x3::_val(ctx).relation = calc::Relation::equivalent;
  x3::_val(ctx).relation_span = x3::_attr(ctx);
};
const auto relation_operator = span_of[lit("<=")][set_relation<calc::Relation::reduces>] |
                               span_of[lit(">=")][set_relation<calc::Relation::reduced_by>] |
                               span_of[lit('=')][set_relation<calc::Relation::equivalent>];
// Additions and `minimal` are accepted after any relation; elab reports them on `=` and `>=`.
const auto reduction_tail = (relation_operator >> -prim::count[set_claim_bits]) >
                            side_name[assign(&ast::ClaimDecl::rhs)] >
                            -(span_of[lit('+')][begin_additions] > counted_list[set_additions]) >
                            -span_of[kw("minimal")][set_minimal];
const auto simulation_tail = span_of[lit('~')][set_simulation] > side_name[assign(&ast::ClaimDecl::rhs)] >
                             kw("by") > kw("simulation") > scenario_name[assign(&ast::ClaimDecl::scenario)] >
                             -(lit('{') > *recovering[scenario_entry[append(&ast::ClaimDecl::overrides)]] > scenario_end);
const auto set_claim_negated = [](auto& ctx) { x3::_val(ctx).negated = true; };
const auto claim_decl_def = annotated[kw("claim") > -kw("not")[set_claim_negated] > side_name[assign(&ast::ClaimDecl::lhs)] >
                            named(reduction_tail | simulation_tail, "a relation ('<=', '=', '>=' or '~')") > end_of<claim_decl_class>];

#include "grammar/catalogue_rules.inc"

const auto set_protocol = [](auto& ctx) {
  protocol_parts& parts = x3::_attr(ctx);
  if (parts.alias) {
    ast::ProtocolAlias alias = std::move(parts.alias_form);
    alias.name = std::move(parts.name);
    alias.span = parts.span;
    x3::_val(ctx) = std::move(alias);
  } else {
    ast::ProtocolDecl block = std::move(parts.block);
    // Items arrive one by one, so the list's capacity is the next power of two: for the common three items
    // (two agents and a link) a quarter of the list was slack, the largest part of a wide spec's trees.
    block.items.shrink_to_fit();
    block.name = std::move(parts.name);
    block.span = parts.span;
    x3::_val(ctx) = std::move(block);
  }
};
const auto declaration_def = import_decl[set_val] | resource_decl[set_val] | robot_decl[set_val] |
                             skill_decl[set_val] | protocol_decl[set_protocol] | part_decl[set_val] |
                             scenario_decl[set_val] | claim_decl[set_val] | catalogue_decl[set_val] |
                             design_decl[set_val];

BOOST_SPIRIT_DEFINE(resource_name, kind_name, robot_name, skill_name, label_name, protocol_name, agent_name,
                    side_name, predicate_name, scenario_name, part_name, key_name, object_name, value_name)
BOOST_SPIRIT_DEFINE(counted_name, counted_list, resource_list, agent_list)
BOOST_SPIRIT_DEFINE(expr, par, post, pre, atom, condition, conjunction, condition_term)
BOOST_SPIRIT_DEFINE(import_decl, resource_decl, robot_decl, skill_decl, protocol_decl, part_decl,
                    scenario_decl, claim_decl)
BOOST_SPIRIT_DEFINE(agent_item, uses_item, link_item, broadcast_item, couple_item, scenario_entry,
                    agent_decl_name, link_first_segment, link_segment, scenario_value, point, rebind,
                    protocol_item, declaration)

#undef IINV_CONSTRUCT

}  // namespace rules

inline const rules::declaration_type& declaration() { return rules::declaration; }

}  // namespace iinv::grammar
// clang-format on
