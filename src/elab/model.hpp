#pragma once
/// A checked program: the calculus objects plus what the front end needs to point back at the source.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ast/declarations.hpp"
#include "calculus/claim.hpp"
#include "calculus/protocol.hpp"
#include "elab/catalogue_model.hpp"
#include "scenario/scenario.hpp"

namespace iinv::elab {

/// A resource claim (`<=`, `=`, `>=`) ready for the prover: the statement it decides and the kernel
/// re-checks, and where it was written.
struct Claim : calc::ClaimStatement {
  diag::Span span;
};

/// `claim A ~ B by simulation S { overrides };`, for the simulator: the overrides checked, to apply after
/// the scenario's own entries.
struct SimulationClaim {
  std::string text;
  bool negated = false;
  std::string lhs;
  std::string rhs;
  std::string scenario;
  sim::ScenarioOverrides overrides;
  diag::Span span;
};

/// A planar part in metres, counter-clockwise as written.
struct Part {
  std::string name;
  std::vector<std::pair<double, double>> polygon;
  diag::Span span;
};

/// `scenario NAME { KEY VALUE; ... }`: its entries checked, in SI units; an experiment applies them on top of
/// its own defaults.
struct Scenario {
  std::string name;
  sim::ScenarioOverrides settings;
  diag::Span span;
};

struct Robot {
  std::string name;
  calc::ResourceCounts inventory;
  diag::Span span;
};

/// Everything a program declares, elaborated.
struct Model {
  calc::ResourceTable resources;
  calc::SkillTable skills;
  std::map<std::string, Robot> robots;
  std::vector<calc::Protocol> protocols;
  std::map<std::string, std::size_t> protocol_index;
  std::map<std::string, diag::Span> protocol_spans;
  std::map<std::string, diag::Span> skill_spans;
  std::vector<Claim> claims;
  std::vector<SimulationClaim> simulation_claims;
  std::vector<Part> parts;
  std::vector<Scenario> scenarios;
  std::map<std::string, Catalogue> catalogues;
  std::vector<Design> designs;

  const calc::Protocol* protocol(const std::string& name) const;
  /// A protocol, or a bare skill as a one-agent protocol on a robot carrying exactly its demand.
  std::optional<calc::Protocol> side(const std::string& name) const;
  /// Whether `side(name)` has one, without building it.
  bool has_side(const std::string& name) const;
  const Part* part(const std::string& name) const;
  const Scenario* scenario(const std::string& name) const;
};

}  // namespace iinv::elab
