#pragma once
/// Elaborated catalogues and design queries (docs/language.md, "Catalogues and designs").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calculus/counts.hpp"
#include "calculus/protocol.hpp"
#include "diag/source_file.hpp"

namespace iinv::elab {

/// A robot type a team may take, at a price per body, with at most `limit` bodies when given.
struct CatalogueRobot {
  std::string robot;
  std::uint64_t cost = 0;
  std::optional<std::uint64_t> limit;
  diag::Span span;
};

/// A resource that may be added to any body of a team, at a price per instance.
struct CataloguePart {
  calc::ResourceId resource = 0;
  std::uint64_t cost = 0;
  diag::Span span;
};

/// A channel a team may buy, any number of times (at most `limit` when given): a link or a broadcast of
/// `bits` bits per message, at a price per channel. A task's channel is carried by one of the same kind
/// with at least its bits (§5.4).
struct CatalogueChannel {
  calc::Channel::Kind kind = calc::Channel::Kind::link;
  std::uint64_t bits = 0;
  std::uint64_t cost = 0;
  diag::Span span;
  std::optional<std::uint64_t> limit;
};

struct Catalogue {
  std::string name;
  std::vector<CatalogueRobot> robots;
  std::vector<CataloguePart> parts;
  std::vector<CatalogueChannel> channels;
  diag::Span span;
};

/// One expected point of a front: least total cost at that added communication and body count.
struct FrontPoint {
  std::uint64_t cost = 0;
  std::uint64_t bits = 0;
  std::uint64_t bodies = 0;
  bool operator==(const FrontPoint&) const = default;
};

/// `design TASKS from CATALOGUE ... : EXPECTATION;`, checked like a claim.
struct Design {
  std::string text;  // as written, for reports
  std::vector<std::string> tasks;
  std::string catalogue;
  std::optional<std::uint64_t> max_bodies;
  std::optional<std::uint64_t> max_bits;
  enum class Expect { cost, front, none } expect = Expect::cost;
  std::uint64_t least_cost = 0;
  std::vector<FrontPoint> front;
  diag::Span span;
};

}  // namespace iinv::elab
