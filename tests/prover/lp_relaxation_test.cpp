// The LP relaxation's dual prices on a problem solved by hand: the price bound they give, checked the way
// the kernel checks it, beats counting where counting is weak.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "calculus/signature.hpp"
#include "driver/check.hpp"
#include "prover/lp_relaxation.hpp"
#include "prover/priced_spec.hpp"

namespace iinv::prover {
namespace {

// The spec of priced_spec.hpp. A is two groups: a with covers {s}, {p}, {q}, and b with the same and a
// wheel each; B offers one p and one wheel; the least cost is 1 (a q).
// The LP: one agent on the free p, the other on q, value 1. Its duals, by hand: the price bound is
// min(y_s, y_p, y_q) + (min(y_s, y_p, y_q) + y_wheel) - y_p - y_wheel (each group at its cheapest cover,
// less the supply's value) with 0 <= y <= cost. Since y_q <= 1 the min is at most 1; for y_p >= 1 the
// bound is at most 2 - y_p, and for y_p < 1 it is y_p. So the optimum 1 needs y_p = y_q = 1 and some
// y_s in [1, 3]. Counting at the root lets each group take the free p and gives 0.
struct Problem {
  driver::CheckedProgram program = driver::load_text("lp_relaxation_test.iinv", test_support::priced_spec);
  calc::CoveringProblem covering;
  Problem() {
    EXPECT_FALSE(program.input_errors());
    const calc::Protocol& a = *program.model.protocol("two");
    const calc::Protocol& b = *program.model.protocol("one");
    const calc::Signature sig = calc::signature(program.model.resources, program.model.skills, b);
    covering = calc::make_covering_problem(program.model.resources, program.model.skills, a, sig);
  }
  std::uint64_t price_of(const calc::ResourceCounts& prices, const std::string& name) const {
    auto id = program.model.resources.find(name);
    EXPECT_TRUE(id.has_value());
    auto it = prices.find(*id);
    return it == prices.end() ? 0 : it->second;
  }
};

TEST(LpRelaxation, DualPricesReachTheLpOptimumWhereCountingGivesZero) {
  Problem pr;
  ASSERT_EQ(pr.covering.groups.size(), 2u);
  ASSERT_EQ(pr.covering.groups[0].covers.size(), 3u);
  const calc::DenseCovering dense(pr.program.model.resources, pr.covering, calc::Measure{{}, false});
  const calc::PartialAssignment root(2);
  EXPECT_EQ(dense.lower_bound(root), 0u);

  LpRelaxation lp(dense);
  const LpSolution s = lp.solve(root);
  ASSERT_TRUE(s.solved);
  const auto one = static_cast<std::uint64_t>(calc::price_scale);
  EXPECT_EQ(pr.price_of(s.prices, "p"), one);
  EXPECT_EQ(pr.price_of(s.prices, "q"), one);
  EXPECT_GE(pr.price_of(s.prices, "s"), one);
  EXPECT_LE(pr.price_of(s.prices, "s"), 3 * one);
  EXPECT_EQ(dense.price_error(s.prices), "");
  EXPECT_EQ(dense.lower_bound(root, s.prices), 1u);
  // The LP's counts: covers are in resource order s, p, q; one agent on p, the other on q.
  ASSERT_EQ(s.x.size(), 2u);
  EXPECT_NEAR(s.x[0][0] + s.x[1][0], 0.0, 1e-9);
  EXPECT_NEAR(s.x[0][1] + s.x[1][1], 1.0, 1e-9);
  EXPECT_NEAR(s.x[0][2] + s.x[1][2], 1.0, 1e-9);
  EXPECT_EQ(dense.value(round_to_assignment(pr.covering, root, s.x)), 1u);
}

TEST(LpRelaxation, DecidedCountsBoundTheLp) {
  // With agent a on {s}: it buys an s (cost 3) and b takes the free p, so the LP and the least cost are
  // both 3; the second solve warm-starts from the first.
  Problem pr;
  const calc::DenseCovering dense(pr.program.model.resources, pr.covering, calc::Measure{{}, false});
  LpRelaxation lp(dense);
  ASSERT_TRUE(lp.solve(calc::PartialAssignment(2)).solved);
  const calc::PartialAssignment a_on_s{{calc::CountInterval{1, 1}}, {}};
  const LpSolution s = lp.solve(a_on_s);
  ASSERT_TRUE(s.solved);
  EXPECT_EQ(dense.lower_bound(a_on_s, s.prices), 3u);
  EXPECT_EQ(round_to_assignment(pr.covering, a_on_s, s.x), (calc::Assignment{{1, 0, 0}, {0, 1, 0}}));
}

TEST(LpRelaxation, CappedAdditionsSolvedFromTheRootBasis) {
  // By hand: two agents each need a sensor and B offers one p. Uncapped, the other agent buys a q (1).
  // With no q bought it buys a p (2); with neither, an s (3). The capped solves start from the uncapped
  // root's basis, as the R* listing's do, and a lifted cap gives back 1.
  Problem pr;
  const calc::DenseCovering dense(pr.program.model.resources, pr.covering, calc::Measure{{}, false});
  const auto type = [&](const char* name) { return *dense.type_of(*pr.program.model.resources.find(name)); };
  constexpr double unbounded = std::numeric_limits<double>::max();
  LpRelaxation lp(dense);
  const calc::PartialAssignment root(2);
  ASSERT_TRUE(lp.solve(root).solved);
  EXPECT_NEAR(lp.objective(), 1.0, 1e-9);
  const std::vector<unsigned char> basis = lp.basis();
  EXPECT_FALSE(basis.empty());
  lp.bound_additions(type("q"), 0, 0);
  lp.start_from(basis);
  ASSERT_TRUE(lp.solve(root).solved);
  EXPECT_NEAR(lp.objective(), 2.0, 1e-9);
  lp.bound_additions(type("p"), 0, 0);
  lp.start_from(basis);
  ASSERT_TRUE(lp.solve(root).solved);
  EXPECT_NEAR(lp.objective(), 3.0, 1e-9);
  lp.bound_additions(type("p"), 0, unbounded);
  lp.bound_additions(type("q"), 0, unbounded);
  lp.start_from(basis);
  ASSERT_TRUE(lp.solve(root).solved);
  EXPECT_NEAR(lp.objective(), 1.0, 1e-9);
}

TEST(LpRelaxation, PricesAboveTheirCostAreNamed) {
  Problem pr;
  const calc::DenseCovering dense(pr.program.model.resources, pr.covering, calc::Measure{{}, false});
  calc::ResourceCounts too_dear;
  too_dear[*pr.program.model.resources.find("q")] = 2 * static_cast<std::uint64_t>(calc::price_scale);
  EXPECT_NE(dense.price_error(too_dear), "");
  // An invalid price set proves nothing: the bound falls back to counting.
  EXPECT_EQ(dense.lower_bound(calc::PartialAssignment(2), too_dear), 0u);
}

}  // namespace
}  // namespace iinv::prover
