// Unit tests of elaboration (src/elab): what each declaration becomes in the model, and which errors a
// broken or duplicate declaration does and does not cause. Expected values are read off the spec text in
// each test by the rules of docs/language.md §3 (cited where a rule decides the number).
#include <gtest/gtest.h>

#include <sstream>

#include "diag/diagnostics.hpp"
#include "elab/elaborate.hpp"
#include "elab/loader.hpp"

namespace iinv::elab {
namespace {

struct Elaborated {
  diag::SourceManager sources;
  diag::Diagnostics diags;
  Model model;

  /// "line:col code" per diagnostic, one a line, in order.
  std::string codes() const {
    std::ostringstream out;
    for (const diag::Diagnostic& d : diags.items()) {
      const diag::LineColumn lc = sources.file(d.span.file).line_column(d.span.begin);
      out << lc.line << ':' << lc.column << ' ' << d.code << '\n';
    }
    return out.str();
  }
  calc::ResourceId id(const std::string& name) const {
    const auto found = model.resources.find(name);
    EXPECT_TRUE(found.has_value()) << name;
    return found.value_or(0);
  }
};

std::unique_ptr<Elaborated> elaborate_text(const std::string& text) {
  auto e = std::make_unique<Elaborated>();
  const LoadedProgram loaded = load_text("t.iinv", text, ".", e->sources, e->diags);
  e->model = elaborate(loaded, e->diags);
  e->diags.sort_and_unique();
  return e;
}

TEST(ElaborateResources, KindsSharingDefaultsCostsAndTheProvidesClosure) {
  const auto e = elaborate_text(
      "resource drive : effector;\n"
      "resource ring : sensor cost 3 provides contact;\n"
      "resource contact : sensor provides touch;\n"
      "resource touch : sensor;\n"
      "resource map : state bits 4096;\n");
  ASSERT_EQ(e->codes(), "");
  const calc::ResourceTable& r = e->model.resources;
  EXPECT_TRUE(r[e->id("drive")].exclusive);  // §3.1: effectors are exclusive by default
  EXPECT_FALSE(r[e->id("ring")].exclusive);  // every other kind shared
  EXPECT_EQ(r[e->id("ring")].cost, 3u);
  EXPECT_EQ(r[e->id("touch")].cost, 1u);  // the default cost
  EXPECT_EQ(r[e->id("map")].bits, 4096u);
  // provides is transitive (ring -> contact -> touch) and reflexive, but not symmetric.
  EXPECT_TRUE(r.serves(e->id("ring"), e->id("touch")));
  EXPECT_TRUE(r.serves(e->id("ring"), e->id("ring")));
  EXPECT_FALSE(r.serves(e->id("touch"), e->id("ring")));
  EXPECT_EQ(r.servers_of(e->id("touch")).size(), 3u);  // touch, contact, ring
}

TEST(ElaborateProtocols, ArraysChannelsAndReBindings) {
  const auto e = elaborate_text(
      "resource motor : effector;\n"
      "resource radio : communication;\n"
      "skill push uses motor;\n"
      "skill listen uses radio;\n"
      "robot bot has motor, radio;\n"
      "robot big-bot has 2 motor, radio;\n"
      "protocol swarm {\n"
      "  agent host : bot runs listen;\n"
      "  agent cell[100] : bot runs push;\n"
      "  link host <-> cell : sync bits 2;\n"
      "  broadcast host -> cell : line bits 19;\n"
      "}\n"
      "protocol strong = swarm with host : big-bot;\n");
  ASSERT_EQ(e->codes(), "");
  const calc::Protocol* swarm = e->model.protocol("swarm");
  ASSERT_NE(swarm, nullptr);
  ASSERT_EQ(swarm->agents.size(), 2u);
  EXPECT_EQ(swarm->agents[1].count, 100u);
  EXPECT_TRUE(swarm->agents[1].is_array);
  ASSERT_EQ(swarm->channels.size(), 2u);
  // §3.4: a link between an agent and an n-element array is n channels, `<->` 2n.
  EXPECT_EQ(swarm->channels[0].multiplicity, 200u);
  EXPECT_EQ(swarm->channels[0].bits, 2u);
  // A broadcast is one channel, however many elements receive it.
  EXPECT_EQ(swarm->channels[1].kind, calc::Channel::Kind::broadcast);
  EXPECT_EQ(swarm->channels[1].multiplicity, 1u);
  const calc::Protocol* strong = e->model.protocol("strong");
  ASSERT_NE(strong, nullptr);
  EXPECT_EQ(strong->agents[0].robot, "big-bot");
  EXPECT_EQ(strong->agents[0].inventory.at(e->id("motor")), 2u);
  EXPECT_EQ(strong->agents[1].robot, "bot");  // the other agent keeps its robot
}

TEST(ElaborateClaims, TheStatementAsWritten) {
  const auto e = elaborate_text(
      "resource motor : effector;\n"
      "resource eye : sensor;\n"
      "skill a uses motor;\n"
      "skill b uses motor, eye;\n"
      "claim not b <=3 a + eye minimal;\n");
  ASSERT_EQ(e->codes(), "");
  ASSERT_EQ(e->model.claims.size(), 1u);
  const Claim& c = e->model.claims[0];
  EXPECT_TRUE(c.negated);
  EXPECT_EQ(c.relation, calc::Relation::reduces);
  EXPECT_EQ(c.bits, 3u);
  EXPECT_EQ(c.lhs, "b");
  EXPECT_EQ(c.rhs, "a");
  EXPECT_TRUE(c.minimal);
  ASSERT_EQ(c.additions.size(), 1u);
  EXPECT_EQ(c.additions.at(e->id("eye")), 1u);
}

// A scenario's entries come out typed and in SI units; a claim's overrides are read on top of its scenario,
// so an epsilon in centimetres is right where the scenario compares poses (docs/simulator.md: epsilon's unit
// follows `compare`), and wrong (an angle is needed) where it compares the default, theta.
TEST(ElaborateScenarios, AClaimsOverridesAreReadOnTopOfItsScenario) {
  const std::string base =
      "resource motor : effector;\n"
      "skill a uses motor;\n"
      "skill b uses motor;\n"
      "scenario poses { compare pose; trials 7; }\n"
      "scenario angles { trials 7; }\n";
  const auto e = elaborate_text(base + "claim a ~ b by simulation poses { epsilon 5 cm; seed 3; };\n");
  ASSERT_EQ(e->codes(), "");
  ASSERT_EQ(e->model.simulation_claims.size(), 1u);
  sim::ScenarioSettings settings;
  e->model.scenario("poses")->settings.apply_to(settings);
  e->model.simulation_claims[0].overrides.apply_to(settings);
  EXPECT_EQ(settings.compare, sim::CompareCoordinates::pose);
  EXPECT_EQ(settings.trials, 7u);
  EXPECT_EQ(settings.seed, 3u);
  EXPECT_DOUBLE_EQ(settings.epsilon, 0.05);  // 5 cm

  // "claim a ~ b by simulation angles { epsilon " is 43 bytes: the value starts at column 44 of line 6.
  const auto wrong = elaborate_text(base + "claim a ~ b by simulation angles { epsilon 5 cm; };\n");
  EXPECT_EQ(wrong->codes(), "6:44 E0903\n");
}

TEST(ElaborateErrors, ADuplicateIsReportedOnceAndTheFirstDeclarationStands) {
  const auto e = elaborate_text(
      "resource a : sensor;\n"
      "resource a : effector;\n");
  EXPECT_EQ(e->codes(), "2:10 E0201\n");
  EXPECT_EQ(e->model.resources[e->id("a")].kind, calc::Kind::sensor);
}

TEST(ElaborateErrors, ABrokenResourceCausesNoFollowOnErrorsWhereItIsUsed) {
  // `sensr` is no kind: one E0301 there. The robot, skill and protocol that use `x` are incomplete, so the
  // demand check of the agent (E0514) and the unknown-name errors (E0401...) stay silent.
  const auto e = elaborate_text(
      "resource x : sensr;\n"
      "robot r has x;\n"
      "skill s uses x;\n"
      "protocol p { agent a : r runs s; }\n");
  EXPECT_EQ(e->codes(), "1:14 E0301\n");
}

TEST(ElaborateErrors, AnUnknownNameIsReportedWhereItIsUsedWithASuggestion) {
  const auto e = elaborate_text(
      "resource motor : effector;\n"
      "skill s uses motr;\n");
  ASSERT_EQ(e->codes(), "2:14 E0401\n");
  const diag::Diagnostic& d = e->diags.items()[0];
  EXPECT_EQ(d.message, "unknown resource 'motr'; did you mean 'motor'?");  // one edit away (diag's rule)
  EXPECT_EQ(d.help, "replace 'motr' with 'motor', or declare it");
}

}  // namespace
}  // namespace iinv::elab
