// The equivalence verdict on synthetic outcomes: sample size, success rates and configurations together.
#include <gtest/gtest.h>

#include "sim/campaign/sequential_plan.hpp"
#include "sim/physics/random.hpp"
#include "sim/stats/equivalence_decision.hpp"

namespace iinv::sim {
namespace {

// n final rotations drawn from N(0, 0.01 rad) (every one within the 10-degree epsilon of the other side's).
SideOutcomes outcomes(std::size_t n, std::uint64_t successes, std::uint64_t seed) {
  Random random(seed);
  SideOutcomes side;
  for (std::size_t i = 0; i < n; ++i) side.configurations.push_back({0, 0, random.normal(0.0, 0.01)});
  side.successes = successes;
  return side;
}

const Metric theta = theta_metric(1);

// One trial each: a zero-width bootstrap interval said "equivalent" before; now the 36-trial minimum of the
// default design (tests/sim/success_rates_test.cpp) makes it inconclusive, asking for 36.
TEST(EquivalenceDecision, OneTrialIsInconclusiveAndSaysHowManyAreNeeded) {
  const EquivalenceResult r = decide_equivalence(outcomes(1, 1, 1), outcomes(1, 1, 2), theta, EquivalenceDesign{});
  EXPECT_EQ(r.verdict, Verdict::inconclusive);
  EXPECT_EQ(r.minimum_trials, 36u);
  EXPECT_EQ(r.trials_needed, 36u);
  EXPECT_NE(r.reason.find("fewer than the 36"), std::string::npos) << r.reason;
}

// 38/40 on both sides: the difference's interval is +- 0.12 by hand (Wilson's (0.835, 0.986) around 0.95),
// inside the 0.25 margin; the configurations are equivalent as in equivalence_test.cpp.
TEST(EquivalenceDecision, EqualSuccessAndCloseConfigurationsAreEquivalent) {
  const EquivalenceResult r = decide_equivalence(outcomes(40, 38, 1), outcomes(40, 38, 2), theta, EquivalenceDesign{});
  EXPECT_EQ(r.success_verdict, Verdict::equivalent);
  EXPECT_EQ(r.configuration_verdict, Verdict::equivalent);
  EXPECT_EQ(r.verdict, Verdict::equivalent);
  EXPECT_NEAR(r.success_difference.high, 0.12, 0.01);
}

// The same configurations with 40/40 against 15/40 reached: the success rates decide "different".
TEST(EquivalenceDecision, FailingRunsCountAgainstEquivalence) {
  const EquivalenceResult r = decide_equivalence(outcomes(40, 40, 1), outcomes(40, 15, 2), theta, EquivalenceDesign{});
  EXPECT_EQ(r.configuration_verdict, Verdict::equivalent);
  EXPECT_EQ(r.success_verdict, Verdict::different);
  EXPECT_EQ(r.verdict, Verdict::different);
}

// 36/40 against 30/40: the interval straddles 0.25. Estimate by hand with Agresti-Caffo rates 37/42 and
// 31/42: z^2 (p(1-p) + q(1-q)) / (0.25 - 0.15)^2 = 3.8415 * 0.29819 / 0.01 = 114.5, so 115 per side.
TEST(EquivalenceDecision, AStraddlingIntervalEstimatesTheTrialsNeeded) {
  const EquivalenceResult r = decide_equivalence(outcomes(40, 36, 1), outcomes(40, 30, 2), theta, EquivalenceDesign{});
  EXPECT_EQ(r.success_verdict, Verdict::inconclusive);
  EXPECT_EQ(r.verdict, Verdict::inconclusive);
  EXPECT_EQ(r.trials_needed, 115u);
}

// `--trials auto` with the defaults (max-trials 1000): six looks, confidence 1 - 0.05/6 each, whose minimum
// is 53 (the same exact power search, by a separate Python enumeration), doubling to 848, then 1000.
// With five looks the minimum is 51 and the schedule 51 ... 816, 1000 has six looks: five do not suffice.
TEST(EquivalenceDecision, SequentialPlanSplitsTheConfidenceOverItsLooks) {
  const SequentialPlan plan = sequential_plan(ScenarioSettings{});
  EXPECT_EQ(plan.looks, 6);
  EXPECT_EQ(plan.look_sizes, (std::vector<std::uint64_t>{53, 106, 212, 424, 848, 1000}));
  ScenarioSettings small;
  small.max_trials = 20;  // below the one-look minimum 36: one look, which will be inconclusive
  EXPECT_EQ(sequential_plan(small).look_sizes, (std::vector<std::uint64_t>{20}));
}

}  // namespace
}  // namespace iinv::sim
