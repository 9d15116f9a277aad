#pragma once
/// Top-level declarations (docs/language.md §3). The grammar is permissive; elab checks meaning.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ast/broken.hpp"
#include "ast/catalogue.hpp"
#include "ast/kind_lists.hpp"
#include "ast/names.hpp"
#include "ast/program.hpp"
#include "calculus/relation.hpp"

namespace iinv::ast {

struct Import {
  std::string path;
  Span path_span;
  Span span;
};

/// An attribute written once or more; the grammar keeps every occurrence so elab can report repeats.
struct ResourceDecl {
  Name name;
  Name kind;                  // checked by elab
  std::vector<Name> sharing;  // `shared` / `exclusive` occurrences
  std::vector<std::pair<std::uint64_t, Span>> bits;
  std::vector<std::pair<std::uint64_t, Span>> cost;
  std::vector<std::vector<Name>> provides;
  std::vector<Name> realizes;
  Span span;
};

struct RobotDecl {
  Name name;
  std::vector<CountedName> inventory;
  Span span;
};

/// `skill NAME[(PARAM)] uses ...;` (primitive) or `skill NAME = EXPR;` (composite).
/// The parameter and the body are boxed: a spec's skills are mostly primitive (see Boxed).
struct SkillDecl {
  Name name;
  Boxed<Name> parameter;
  bool composite = false;
  std::vector<CountedName> uses;
  Boxed<Expr> body;  // set when composite
  Span span;
};

/// One declared agent name, `a` or `cell[7000]`.
struct AgentName {
  Name name;
  std::optional<std::uint64_t> array_size;
  Span span;
};

struct AgentItem {
  std::vector<AgentName> names;
  Name robot;
  Expr program;
  Span span;
};

struct UsesItem {
  std::vector<CountedName> resources;
  Span span;
};

/// `A -> B1, B2` or `A <-> B`, one source and its targets.
struct LinkSegment {
  Name from;
  bool both_ways = false;
  std::vector<Name> to;
  Span span;
};

struct LinkItem {
  std::vector<LinkSegment> segments;
  Name label;
  std::optional<std::uint64_t> bits;
  Span span;
};

struct BroadcastItem {
  Name from;
  std::vector<Name> to;
  Name label;
  std::optional<std::uint64_t> bits;
  Span span;
};

struct CoupleItem {
  std::vector<Name> agents;
  Name object;
  Span span;
};

using ProtocolItem = std::variant<AgentItem, UsesItem, LinkItem, BroadcastItem, CoupleItem>;

struct ProtocolDecl {
  Name name;
  std::vector<ProtocolItem> items;
  std::vector<Name> broken_agents;  // agents of items dropped by error recovery after their names were read
  Span span;
};

/// `protocol NEW = OLD with AGENT : ROBOT, ...;`
struct ProtocolAlias {
  Name name;
  Name base;
  std::vector<std::pair<Name, Name>> rebinds;  // agent, robot
  Span span;
};

struct Point {
  Quantity x;
  Quantity y;
};

struct PartDecl {
  Name name;
  std::vector<Point> polygon;
  Span span;
};

/// A scenario value: a number with unit, a range `LOW .. HIGH`, a bare name, or a string.
struct ScenarioValue {
  enum class Kind { number, range, name, string } kind = Kind::number;
  Quantity low;   // number, or a range's low end
  Quantity high;  // a range's high end
  Name name;      // a bare name, or a string's text
  Span span;
};

/// `KEY VALUE VALUE ...;`
struct ScenarioEntry {
  Name key;
  std::vector<ScenarioValue> values;
  Span span;
};

struct ScenarioDecl {
  Name name;
  std::vector<ScenarioEntry> entries;
  Span span;
};

/// `claim [not] LHS REL[K] RHS [+ additions] [minimal];` or `claim A ~ B by simulation S { ... };`
/// The members are ordered by size, so that no padding makes the claim, and with it every entry of a
/// file's declaration list, larger; the scenario is boxed, as most claims are not simulation claims.
struct ClaimDecl {
  Name lhs;
  Name rhs;
  std::vector<CountedName> additions;
  std::vector<ScenarioEntry> overrides;
  std::optional<std::uint64_t> bits;
  Boxed<Name> scenario;  // set when by_simulation
  Span relation_span;
  Span additions_span;  // from `+` to the last addition; empty when none
  Span minimal_span;
  Span span;
  calc::Relation relation = calc::Relation::reduces;
  bool negated = false;
  bool minimal = false;
  bool by_simulation = false;
};

using Declaration = std::variant<Import, ResourceDecl, RobotDecl, SkillDecl, ProtocolDecl, ProtocolAlias, PartDecl,
                                 ScenarioDecl, ClaimDecl, CatalogueDecl, DesignDecl>;

/// One parsed file.
struct File {
  diag::FileId file = 0;
  KindLists<Declaration> declarations;  // each kind in a list of its own, and the order they were written in
  std::vector<BrokenDecl> broken;       // declarations dropped after their name was read
  std::vector<Import> broken_imports;   // imports dropped after their path was read: still followed
};

}  // namespace iinv::ast
