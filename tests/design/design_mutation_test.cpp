// Edits of a design's evidence are rejected: team trees by the team checker (and the kernel for their fixed
// teams), serving certificates by the kernel.
#include <gtest/gtest.h>

#include "design/design_support.hpp"
#include "design/team_check.hpp"

namespace iinv {
namespace {

// The first random instance whose least search has a split tree with a priced and a fixed leaf.
struct Instance {
  driver::CheckedProgram program;
  design::DesignResult result;
};

std::optional<Instance> instance_with_splits() {
  std::mt19937 rng(20261217);
  for (int i = 0; i < 60; ++i) {
    Instance in{driver::load_text("mutation.iinv", test_support::random_design_spec(rng)), {}};
    if (in.program.input_errors()) continue;
    in.result = design::run_design(in.program.model, design::DesignQuery{"task from lab", {"task"}, "lab", {}, {}}, {});
    if (in.result.front.empty() || in.result.budget_exhausted) continue;
    const design::TeamNode& root = in.result.tasks[0].solves[0].least.tree;
    if (root.kind == design::TeamNode::Kind::split) return in;
  }
  return std::nullopt;
}

template <typename F>
void visit(design::TeamNode& n, F&& f) {
  f(n);
  for (design::TeamChild& c : n.children) visit(c.node, f);
}

TEST(DesignMutation, EditedTreesAreRejected) {
  auto in = instance_with_splits();
  ASSERT_TRUE(in.has_value());
  const design::TaskDesign& task = in->result.tasks[0];
  const design::TeamProblem& p = *task.problem;
  const design::LeastTeam& least = task.solves[0].least;
  ASSERT_EQ(design::check_team_tree(p, least.max_bodies, least.tree, least.threshold), "");

  // One more than the least cost cannot be proved: the least team itself is in some leaf.
  EXPECT_NE(design::check_team_tree(p, least.max_bodies, least.tree, least.threshold + 1), "");

  int edits = 0;
  {  // a gap in a split
    design::TeamNode t = least.tree;
    t.children.back().range.hi -= t.children.back().range.hi > t.children.back().range.lo ? 1 : 0;
    if (t.children.back().range.hi == least.tree.children.back().range.hi) t.children.pop_back();
    EXPECT_NE(design::check_team_tree(p, least.max_bodies, t, least.threshold), "");
    ++edits;
  }
  {  // a priced leaf's price raised past its resource's weight
    design::TeamNode raised = least.tree;
    bool raised_one = false;
    visit(raised, [&](design::TeamNode& n) {
      if (!raised_one && n.kind == design::TeamNode::Kind::priced && !n.prices[0].empty()) {
        auto& [id, numerator] = *n.prices[0].begin();
        numerator = p.weighted[id].cost * static_cast<std::uint64_t>(calc::price_scale) + 1;
        raised_one = true;
      }
    });
    if (raised_one) {
      EXPECT_NE(design::check_team_tree(p, least.max_bodies, raised, least.threshold), "");
      ++edits;
    }
  }
  {  // a fixed team's kernel tree with a leaf's bound overstated
    design::TeamNode t = least.tree;
    bool edited = false;
    visit(t, [&](design::TeamNode& n) {
      if (!edited && n.kind == design::TeamNode::Kind::fixed && n.additions_threshold > 0) {
        std::function<void(calc::BoundNode&)> bump = [&](calc::BoundNode& b) {
          if (edited) return;
          if (b.leaf) {
            b.bound += 1'000'000;
            edited = true;
          }
          for (calc::BoundChild& c : b.children) bump(c.node);
        };
        bump(n.additions);
      }
    });
    if (edited) {
      EXPECT_NE(design::check_team_tree(p, least.max_bodies, t, least.threshold), "");
      ++edits;
    }
  }
  EXPECT_GE(edits, 2);
}

TEST(DesignMutation, EditedServingCertificatesAreRejected) {
  auto in = instance_with_splits();
  ASSERT_TRUE(in.has_value());
  const design::FrontPoint& point = in->result.front.front();
  ASSERT_TRUE(point.serving.certificate != nullptr);
  kernel::Certificate cert = *point.serving.certificate;
  ASSERT_TRUE(kernel::check_certificate(cert).accepted());
  ASSERT_TRUE(cert.directions.front().installation.has_value());
  // Move one agent of the first group to no cover at all: the counts no longer add up.
  calc::Assignment& x = *cert.directions.front().installation;
  ASSERT_FALSE(x.empty());
  ASSERT_FALSE(x[0].empty());
  x[0][0] += 1;
  EXPECT_FALSE(kernel::check_certificate(cert).accepted());
}

}  // namespace
}  // namespace iinv
