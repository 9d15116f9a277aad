// Fronts: the bundled design specs (derived by hand in specs/design.iinv), random small catalogues against
// brute force over team multisets, budgets, and tasks no team serves.
#include <gtest/gtest.h>

#include "design/design_support.hpp"
#include "design/team_check.hpp"

namespace iinv {
namespace {

std::vector<elab::FrontPoint> points(const design::DesignResult& r) {
  std::vector<elab::FrontPoint> out;
  for (const design::FrontPoint& p : r.front) out.push_back({p.cost, p.bits, p.bodies});
  return out;
}

TEST(DesignFront, BundledSpecComesOutAsWritten) {
  // specs/design.iinv states each front by hand: e.g. Pusher/Steerer needs translate, two rotate motors,
  // orientation and path-info on two bodies; Lily (10) brings all but the second rotate motor, Camel (7)
  // has one, so 17; Lily + Tommy would be 22 and a Camel alone lacks orientation and path-info.
  driver::CheckedProgram p = driver::load(std::filesystem::path(IINV_SOURCE_DIR) / "specs/design.iinv");
  ASSERT_FALSE(p.input_errors());
  ASSERT_EQ(p.model.designs.size(), 9u);
  prover::ProverOptions options;
  for (const elab::Design& d : p.model.designs) {
    design::DesignResult r = design::run_design(p.model, design::query_of(d), options);
    design::judge(r, d);
    EXPECT_TRUE(r.certificates_ok) << d.text;
    EXPECT_EQ(r.as_written, std::optional<bool>(true)) << d.text << ": " << r.verdict_detail;
    for (const design::FrontPoint& fp : r.front) {
      EXPECT_TRUE(fp.proved) << d.text;
      ASSERT_TRUE(fp.serving.certificate != nullptr);
      EXPECT_TRUE(kernel::check_certificate(*fp.serving.certificate).accepted()) << d.text;
    }
  }
}

TEST(DesignFront, RandomCataloguesMatchBruteForce) {
  std::mt19937 rng(20261217);
  int with_splits = 0;
  int served = 0;
  int tied = 0;
  for (int instance = 0; instance < 30; ++instance) {
    const std::string spec = test_support::random_design_spec(rng);
    driver::CheckedProgram p = driver::load_text("random.iinv", spec + "design task from lab : none;\n");
    ASSERT_FALSE(p.input_errors()) << spec;
    design::DesignResult r = design::run_design(p.model, design::query_of(p.model.designs[0]), prover::ProverOptions{});
    ASSERT_FALSE(r.budget_exhausted) << spec;
    EXPECT_TRUE(r.certificates_ok) << spec;
    const auto problem = design::make_team_problem(p.model, p.model.catalogues.at("lab"), *p.model.side("task"), {});
    ASSERT_TRUE(problem.problem.has_value());
    EXPECT_EQ(points(r), test_support::brute_force_front(*problem.problem)) << spec;
    // Ties: brute force counts the teams at each point (the random labs have few types: no list cap).
    const std::vector<elab::FrontPoint> teams = test_support::brute_force_teams(*problem.problem);
    for (const design::FrontPoint& fp : r.front) {
      const auto here = std::count(teams.begin(), teams.end(), elab::FrontPoint{fp.cost, fp.bits, fp.bodies});
      EXPECT_TRUE(fp.ties_complete) << spec;
      EXPECT_EQ(fp.teams_here, static_cast<std::uint64_t>(here)) << spec;
      EXPECT_EQ(fp.ties.size() + 1, std::min<std::size_t>(static_cast<std::size_t>(here), design::tie_list_cap + 1));
      tied += here > 1 ? 1 : 0;
    }
    served += r.front.empty() ? 0 : 1;
    for (const design::TaskSolve& s : r.tasks[0].solves) {
      if (s.least.tree.kind == design::TeamNode::Kind::split) ++with_splits;
    }
  }
  EXPECT_GT(with_splits, 0);  // the instances exercise split trees, not only root bounds
  EXPECT_GT(served, 15);      // and most have teams that serve (the rest are refuted by trees)
  EXPECT_GT(tied, 0);         // and some points have ties
}

TEST(DesignFront, ServingClaimsDoNotSearchLeastAdditions) {
  // Regression: every front point's serving claim used to search its R* as well (LeastAdditions::always),
  // which the design never reads; on labs of 20-40 robot types that search was most of a query's time.
  driver::CheckedProgram p = driver::load(std::filesystem::path(IINV_SOURCE_DIR) / "specs/design.iinv");
  ASSERT_FALSE(p.input_errors());
  prover::ProverOptions options;
  options.least = prover::LeastAdditions::always;  // what the CLI passes with -v
  std::size_t claims = 0;
  for (const elab::Design& d : p.model.designs) {
    const design::DesignResult r = design::run_design(p.model, design::query_of(d), options);
    for (const design::FrontPoint& fp : r.front) {
      ASSERT_EQ(fp.serving.verdict, prover::Verdict::holds) << d.text;
      for (const prover::DirectionResult& dir : fp.serving.directions) EXPECT_FALSE(dir.least.searched) << d.text;
      ++claims;
    }
  }
  EXPECT_GT(claims, 0u);
}

TEST(DesignFront, ATinyBudgetIsReportedNotGuessed) {
  std::mt19937 rng(7);
  driver::CheckedProgram p = driver::load_text("budget.iinv", test_support::random_design_spec(rng));
  ASSERT_FALSE(p.input_errors());
  prover::ProverOptions options;
  options.budget = 1;
  std::vector<design::DesignResult> r;
  r.push_back(design::run_design(p.model, design::DesignQuery{"task from lab", {"task"}, "lab", {}, {}}, options));
  EXPECT_TRUE(r[0].budget_exhausted);
  EXPECT_EQ(design::exit_code(r), 3);
}

TEST(DesignFront, NoServingTeamIsRefutedByACheckedTree) {
  // `eye` is demanded, no robot carries it and the catalogue does not offer it.
  driver::CheckedProgram p = driver::load_text(
      "none.iinv",
      "resource motor : effector;\nresource eye : sensor;\nrobot Bot has motor, eye;\nrobot Blind has motor;\n"
      "skill look uses eye, motor;\nprotocol watch { agent a : Bot runs look; }\n"
      "catalogue lab { robot Blind cost 3; resource motor cost 1; }\n");
  ASSERT_FALSE(p.input_errors());
  std::vector<design::DesignResult> results;
  results.push_back(design::run_design(p.model, design::DesignQuery{"watch from lab", {"watch"}, "lab", {}, {}}, {}));
  const design::DesignResult& r = results[0];
  ASSERT_EQ(r.tasks.size(), 1u);
  ASSERT_EQ(r.tasks[0].solves.size(), 1u);
  EXPECT_EQ(r.tasks[0].solves[0].least.status, design::LeastTeam::Status::none);
  EXPECT_EQ(r.tasks[0].solves[0].check_error, "");
  EXPECT_TRUE(r.front.empty());
  EXPECT_EQ(design::exit_code(results), 1);
}

}  // namespace
}  // namespace iinv
