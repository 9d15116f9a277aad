#pragma once
/// `catalogue` and `design` declarations (docs/language.md, "Catalogues and designs"). Plain syntax; elab
/// checks meaning (every attribute occurrence is kept so repeats can be reported).
#include <cstdint>
#include <utility>
#include <vector>

#include "ast/names.hpp"

namespace iinv::ast {

using SpannedCount = std::pair<std::uint64_t, Span>;

/// `robot NAME cost N [limit M];` inside a catalogue.
struct CatalogueRobotItem {
  Name robot;
  std::vector<SpannedCount> cost;
  std::vector<SpannedCount> limit;
  Span span;
};

/// `resource NAME cost N;` inside a catalogue: a part that may be added to any body of a team.
struct CataloguePartItem {
  Name resource;
  std::vector<SpannedCount> cost;
  Span span;
};

/// `link bits N cost C;` or `broadcast bits N cost C;` inside a catalogue: a channel a team may buy.
struct CatalogueChannelItem {
  bool broadcast = false;
  std::vector<SpannedCount> bits;
  std::vector<SpannedCount> cost;
  std::vector<SpannedCount> limit;
  Span span;
};

/// `catalogue NAME { robot ...; resource ...; link ...; broadcast ...; }`
struct CatalogueDecl {
  Name name;
  std::vector<CatalogueRobotItem> robots;
  std::vector<CataloguePartItem> parts;
  std::vector<CatalogueChannelItem> channels;
  Span span;
};

/// `(COST, BITS, BODIES)`: one point of an expected front.
struct FrontPointSyntax {
  SpannedCount cost;
  SpannedCount bits;
  SpannedCount bodies;
  Span span;
};

/// `design TASK[, TASK...] from CATALOGUE [max-bodies N] [max-bits K] : EXPECTATION;`
/// EXPECTATION is `cost N` (the least cost), `front POINT, ...` (the whole front) or `none`.
struct DesignDecl {
  std::vector<Name> tasks;
  Name catalogue;
  std::vector<SpannedCount> max_bodies;
  std::vector<SpannedCount> max_bits;
  enum class Expect { cost, front, none } expect = Expect::cost;
  SpannedCount least_cost;
  std::vector<FrontPointSyntax> front;
  Span expectation_span;
  Span span;
};

}  // namespace iinv::ast
