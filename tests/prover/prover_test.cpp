// The prover on small covering problems whose optimum is worked out by hand in the comment above each
// test, and cross-checked with the brute-force enumeration of brute_force.hpp.
#include <gtest/gtest.h>

#include "driver/check.hpp"
#include "prover/brute_force.hpp"
#include "prover/search.hpp"

namespace iinv::prover {
namespace {

struct Loaded {
  driver::CheckedProgram program;
  DirectionResult reduce(const std::string& from, const std::string& to, ProverOptions options = {}) const {
    const auto a = program.model.side(from);
    const auto b = program.model.side(to);
    EXPECT_TRUE(a && b);
    return least_reduction(program.model.resources, program.model.skills, *a, *b, options);
  }
  std::string names(const calc::ResourceCounts& c) const { return calc::format_counts(program.model.resources, c); }
  std::set<std::string> least(const DirectionResult& d) const {
    std::set<std::string> out;
    for (const auto& a : d.least.least_additions) out.insert(names(a));
    return out;
  }
};

Loaded load(const std::string& text) {
  Loaded l{driver::load_text("prover_test.iinv", text)};
  std::string all;
  for (const auto& d : l.program.diags.items()) all += d.message + "\n";
  EXPECT_FALSE(l.program.input_errors()) << all;
  return l;
}

constexpr const char* provides_chain = R"(
resource contact : sensor;
resource orientation : sensor;
resource bumper : sensor cost 3 provides contact, orientation;
resource ring : sensor cost 2 provides bumper;
resource motor : effector cost 5;
robot Big has ring, motor;
robot Small has contact, orientation, motor;
robot Bare has motor;
skill feel uses contact;
skill face uses orientation;
skill push uses motor;
protocol pair { agent a, b : Small runs feel | face | push; }
protocol one-ring { agent r : Big runs feel | face | push; }
protocol bare { agent m : Bare runs push; }
protocol crowd { agent cell[11000] : Small runs feel | push; }
protocol host { agent h : Big runs feel | push; }
)";

TEST(Least, NothingToAddWhenBHasMore) {
  // one-ring <= pair: r needs {contact, orientation, motor}; pair's signature has 2 of each. Cost 0.
  const Loaded l = load(provides_chain);
  const DirectionResult d = l.reduce("one-ring", "pair");
  EXPECT_TRUE(d.least.complete);
  EXPECT_EQ(d.least.value, 0u);
  EXPECT_EQ(l.least(d), (std::set<std::string>{""}));
}

TEST(Least, ProvidesChainMakesTheCheapestServerTheAnswer) {
  // pair <= one-ring: two agents need contact+orientation and a motor each. B has one ring (serves both
  // sensors, transitively) and one motor. The second agent needs a motor (5) and contact + orientation:
  // contact + orientation cost 2, a ring 2, a bumper 3. Least cost 7 with two alternatives:
  // {motor, ring} and {contact, motor, orientation}.
  const Loaded l = load(provides_chain);
  const DirectionResult d = l.reduce("pair", "one-ring");
  EXPECT_EQ(d.least.value, 7u);
  EXPECT_EQ(l.least(d), (std::set<std::string>{"motor, ring", "contact, motor, orientation"}));
  const auto brute = testing::brute_least(l.program.model.resources, d.problem);
  EXPECT_EQ(brute.least_cost, 7u);
  EXPECT_EQ(brute.least_additions.size(), 2u);
}

TEST(Least, EverythingAddedFromABareRobot) {
  // pair <= bare: B offers one motor only. Two agents: +1 motor (5) and twice the sensors (2 each): 9.
  // The sensors of each agent: {contact, orientation} or {ring}; two agents choose independently, so
  // the least multisets are {motor, 2 ring}, {motor, ring, contact, orientation}, {motor, 2 contact, 2 orientation}.
  const Loaded l = load(provides_chain);
  const DirectionResult d = l.reduce("pair", "bare");
  EXPECT_EQ(d.least.value, 9u);
  EXPECT_EQ(l.least(d), (std::set<std::string>{"motor, 2 x ring", "contact, motor, orientation, ring",
                                               "2 x contact, motor, 2 x orientation"}));
}

TEST(Least, AnArrayCostsAboutWhatOneElementCosts) {
  // crowd <= host: 11,000 elements each need contact and a motor; host has one ring and one motor.
  // 10,999 motors (5 each) and 10,999 contacts (1 each, cheaper than a ring): 10,999 * 6 = 65,994.
  const Loaded l = load(provides_chain);
  ProverOptions small_budget;
  small_budget.budget = 20'000;  // grouping makes this a handful of nodes, not 11,000 levels
  const DirectionResult d = l.reduce("crowd", "host", small_budget);
  EXPECT_TRUE(d.least.complete);
  EXPECT_EQ(d.least.value, 10'999u * 6u);
  EXPECT_EQ(l.least(d), (std::set<std::string>{"10999 x contact, 10999 x motor"}));
}

TEST(Least, ChannelsAddTheirUnmatchedBits) {
  // A: links of 8 and 2 bits; B: one of 4 bits. The 2-bit one fits, the 8-bit one is added: k* = 8.
  const Loaded l = load(std::string(provides_chain) + R"(
protocol talk { agent a, b : Small runs feel; link a -> b : x bits 8; link b -> a : y bits 2; }
protocol quiet { agent a, b : Small runs feel; link a -> b : x bits 4; }
)");
  EXPECT_EQ(l.reduce("talk", "quiet").channels.unmatched_bits, 8u);
  EXPECT_EQ(l.reduce("quiet", "talk").channels.unmatched_bits, 0u);
}

TEST(Search, FindInstallationAndItsTree) {
  const Loaded l = load(provides_chain);
  const DirectionResult d = l.reduce("pair", "one-ring");
  Budget budget;
  // With + motor, ring the installation exists; with + motor alone it does not (a sensor is missing).
  const auto& r = l.program.model.resources;
  const Feasibility yes = find_installation(r, d.problem, {{*r.find("motor"), 1}, {*r.find("ring"), 1}}, budget);
  EXPECT_EQ(yes.status, Feasibility::Status::feasible);
  const Feasibility no = find_installation(r, d.problem, {{*r.find("motor"), 1}}, budget);
  EXPECT_EQ(no.status, Feasibility::Status::infeasible);
  const calc::DenseCovering dense(r, d.problem, calc::Measure{{{*r.find("motor"), 1}}, true});
  EXPECT_TRUE(kernel::check_tree(dense, no.tree, 1).accepted());
}

TEST(Search, ATinyBudgetIsReportedNotGuessed) {
  const Loaded l = load(provides_chain);
  const DirectionResult d = l.reduce("pair", "bare");
  Budget budget{1};
  const Optimum o = minimize(l.program.model.resources, d.problem, calc::Measure{{}, false}, budget);
  EXPECT_FALSE(o.complete);
  Budget none{0};
  const Feasibility f = find_installation(l.program.model.resources, d.problem, {}, none);
  EXPECT_EQ(f.status, Feasibility::Status::budget);
}

TEST(Search, ProveLowerBoundGivesACounterexampleAtTheOptimum) {
  // pair <= one-ring costs 7: a bound of 7 is provable, 8 is not (an assignment of cost 7 exists).
  const Loaded l = load(provides_chain);
  const DirectionResult d = l.reduce("pair", "one-ring");
  const calc::DenseCovering dense(l.program.model.resources, d.problem, calc::Measure{{}, false});
  Budget budget;
  const LowerBoundProof seven = prove_lower_bound(dense, 7, budget);
  EXPECT_EQ(seven.status, LowerBoundProof::Status::proved);
  EXPECT_TRUE(kernel::check_tree(dense, seven.tree, 7).accepted());
  const LowerBoundProof eight = prove_lower_bound(dense, 8, budget);
  ASSERT_EQ(eight.status, LowerBoundProof::Status::counterexample);
  EXPECT_EQ(dense.value(eight.counterexample), 7u);
}

TEST(Claims, BudgetExhaustionIsUnknownNeverAVerdict) {
  // The root bound of this claim is 0 (one ring and one motor are free), so deciding it takes a split;
  // one node is not enough. (A claim refuted by counting at the root would be decided in one node.)
  driver::CheckedProgram p =
      driver::load_text("budget.iinv", std::string(provides_chain) + "claim pair <= one-ring + motor, ring;\n");
  ProverOptions tiny;
  tiny.budget = 1;
  driver::decide_all(p, tiny);
  ASSERT_EQ(p.claims.size(), 1u);
  EXPECT_EQ(p.claims[0].result.verdict, Verdict::unknown);
  EXPECT_FALSE(p.claims[0].result.as_written);
}

TEST(Claims, MinimalIsCheckedBothForCostAndInclusion) {
  // pair <= one-ring + motor, ring is least (cost 7); + motor, bumper costs 8, so it is not minimal.
  driver::CheckedProgram p = driver::load_text("minimal.iinv", std::string(provides_chain) + R"(
claim pair <= one-ring + motor, ring minimal;
claim not pair <= one-ring + motor, bumper minimal;
claim not pair <= one-ring + motor minimal;
)");
  driver::decide_all(p, ProverOptions{});
  for (const auto& c : p.claims) {
    EXPECT_TRUE(c.result.as_written) << c.source->text;
    EXPECT_TRUE(c.result.kernel.accepted()) << c.source->text << ": " << c.result.kernel.detail;
  }
}

}  // namespace
}  // namespace iinv::prover
