// Ties: every team at a front point is counted, the others are listed (up to tie_list_cap) and each comes
// with a kernel-checked serving certificate. The counts are by hand: identical robot types at one price.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "calculus/cover_memo.hpp"
#include "calculus/signature.hpp"
#include "design/front.hpp"
#include "design/team_problem.hpp"
#include "driver/check.hpp"

namespace iinv {
namespace {

// `types` robot types with the same inventory and price 5, no parts; the task has `agents` agents that
// each need the motor and the eye one body brings.
std::string identical_types(int types, int agents, const std::string& limits = "") {
  std::string s = "resource motor : effector;\nresource eye : sensor;\nrobot Any has motor, eye;\n";
  for (int t = 0; t < types; ++t) s += fmt::format("robot R{} has motor, eye;\n", t);
  s += fmt::format("skill look uses motor, eye;\nprotocol task {{ agent a[{}] : Any runs look; }}\ncatalogue lab {{\n",
                   agents);
  for (int t = 0; t < types; ++t) s += fmt::format("  robot R{} cost 5{};\n", t, limits);
  return s + "}\n";
}

design::DesignResult run(const std::string& spec) {
  driver::CheckedProgram p = driver::load_text("ties.iinv", spec);
  EXPECT_FALSE(p.input_errors()) << spec;
  return design::run_design(p.model, design::DesignQuery{"task from lab", {"task"}, "lab", {}, {}}, {});
}

// The front is one point at (cost, 0, bodies) with `teams` teams, all counted, every certificate accepted.
// False (and a failure) when the front is not one point.
bool expect_one_point(const design::DesignResult& r, std::uint64_t cost, std::uint64_t bodies, std::uint64_t teams) {
  if (r.front.size() != 1) {
    ADD_FAILURE() << "a front of " << r.front.size() << " points";
    return false;
  }
  EXPECT_EQ(r.front[0].cost, cost);
  EXPECT_EQ(r.front[0].bodies, bodies);
  EXPECT_TRUE(r.front[0].ties_complete);
  EXPECT_EQ(r.front[0].teams_here, teams);
  EXPECT_TRUE(r.certificates_ok);
  return true;
}

TEST(DesignTies, EveryTeamAtThePointIsCountedAndListed) {
  // Two agents on two of three identical types (limit 2 each): the multisets of size 2 from 3 types,
  // C(3 + 2 - 1, 2) = 6 teams, all at (10, 0, 2).
  const design::DesignResult r = run(identical_types(3, 2, " limit 2"));
  ASSERT_TRUE(expect_one_point(r, 10, 2, 6));
  const design::FrontPoint& p = r.front[0];
  ASSERT_EQ(p.ties.size(), 5u);
  for (const design::TiedPoint& t : p.ties) {
    EXPECT_NE(t.team, p.team);
    EXPECT_EQ(design::TeamProblem::bodies(t.team), 2u);
    EXPECT_EQ(t.serving.verdict, prover::Verdict::holds) << t.serving.claim.text;
    EXPECT_TRUE(t.serving.kernel.accepted()) << t.serving.claim.text;
  }
}

TEST(DesignTies, RegionsOfDearerTeamsArePrunedAndTheCountStaysExact) {
  // Seven types with the same inventory, R0-R3 at 5 and R4-R6 at 6 (limit 3 each); three agents. The least
  // cost is 15: three bodies of R0-R3, the multisets of size 3 from 4 types, C(4 + 3 - 1, 3) = 20 teams;
  // a team with any body of R4-R6 costs at least 16, so the tie search must prune those regions (by its
  // own LP's prices or by an earlier LP's) without losing any of the 20.
  std::string spec = identical_types(7, 3, " limit 3");
  for (int t = 4; t < 7; ++t) {
    const std::string from = fmt::format("robot R{} cost 5", t);
    spec.replace(spec.find(from), from.size(), fmt::format("robot R{} cost 6", t));
  }
  const design::DesignResult r = run(spec);
  ASSERT_TRUE(expect_one_point(r, 15, 3, 20));
  EXPECT_EQ(r.front[0].ties.size(), design::tie_list_cap);
  for (const design::TiedPoint& t : r.front[0].ties) {
    EXPECT_EQ(t.team[4] + t.team[5] + t.team[6], 0u) << design::team_name(*r.tasks[0].problem, t.team);
  }
}

TEST(DesignTies, TheListIsCappedButTheCountIsNot) {
  // One agent, tie_list_cap + 3 identical types: that many one-body teams at (5, 0, 1); the list stops.
  const int types = static_cast<int>(design::tie_list_cap) + 3;
  const design::DesignResult r = run(identical_types(types, 1));
  ASSERT_EQ(r.front.size(), 1u);
  EXPECT_EQ(r.front[0].teams_here, static_cast<std::uint64_t>(types));
  EXPECT_EQ(r.front[0].ties.size(), design::tie_list_cap);
  EXPECT_TRUE(r.front[0].ties_complete);
}

TEST(DesignTies, TheServingClaimsShareOneMemoOfCovers) {
  // The case above by hand (6 teams at (10, 0, 2)), each listed tie's serving claim decided through one
  // memo of covers: the caller's over the same table, or the query's own when the caller's is over another
  // table (another program, its ids naming other resources, its memo filled by its own claims' demands).
  const std::string spec = identical_types(3, 2, " limit 2");
  driver::CheckedProgram p = driver::load_text("ties.iinv", spec);
  ASSERT_FALSE(p.input_errors());
  driver::CheckedProgram other =
      driver::load_text("other.iinv",
                        "resource eye : sensor;\nresource motor : effector;\nrobot B has eye;\nskill s uses eye;\n"
                        "protocol q { agent a[2] : B runs s; }\n");
  ASSERT_FALSE(other.input_errors());
  calc::CoverMemo same(p.model.resources), foreign(other.model.resources);
  calc::signature(other.model.resources, other.model.skills, *other.model.side("q"), &foreign);
  for (calc::CoverMemo* memo : {&same, &foreign}) {
    prover::ProverOptions options;
    options.covers = memo;
    const design::DesignResult r =
        design::run_design(p.model, design::DesignQuery{"task from lab", {"task"}, "lab", {}, {}}, options);
    ASSERT_TRUE(expect_one_point(r, 10, 2, 6));
    ASSERT_EQ(r.front[0].ties.size(), 5u);
    EXPECT_TRUE(r.front[0].serving.kernel.accepted());
    for (const design::TiedPoint& t : r.front[0].ties) EXPECT_TRUE(t.serving.kernel.accepted()) << t.serving.claim.text;
  }
}

TEST(DesignTies, AUniqueTeamHasNoTies) {
  // One type at 5 and one at 6: only the cheaper serves at the least cost.
  std::string spec = identical_types(2, 1);
  spec.replace(spec.rfind("cost 5"), 6, "cost 6");
  const design::DesignResult r = run(spec);
  ASSERT_EQ(r.front.size(), 1u);
  EXPECT_EQ(r.front[0].cost, 5u);
  EXPECT_EQ(r.front[0].teams_here, 1u);
  EXPECT_TRUE(r.front[0].ties.empty());
}

}  // namespace
}  // namespace iinv
