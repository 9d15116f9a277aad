// RecentPrices: a kept price vector closes a region when its team price bound reaches the threshold. The
// bounds are by hand from docs/design.md's formula: A's groups at their cheapest cover, plus the least sum
// of reduced costs (cost - prices . supply) over the region's teams.
#include <gtest/gtest.h>

#include <memory>

#include "design/team_bound.hpp"
#include "design/team_problem.hpp"
#include "driver/check.hpp"

namespace iinv {
namespace {

// R0 (5) carries a motor and an eye, R1 (6) two motors and an eye; three agents each need a motor and an eye.
// (Two motors, since a motor is exclusive: a body brings both; one eye serves every use on its body.)
constexpr const char* spec =
    "resource motor : effector;\nresource eye : sensor;\nrobot Any has motor, eye;\nrobot R0 has motor, eye;\n"
    "robot R1 has 2 motor, eye;\nskill look uses motor, eye;\nprotocol task { agent a[3] : Any runs look; }\n"
    "catalogue lab {\n  robot R0 cost 5;\n  robot R1 cost 6;\n}\n";

TEST(DesignBound, RecentPricesCloseARegionOnlyAtTheirBound) {
  driver::CheckedProgram p = driver::load_text("bound.iinv", spec);
  ASSERT_FALSE(p.input_errors());
  auto made = design::make_team_problem(p.model, p.model.catalogues.at("lab"), *p.model.side("task"), {});
  ASSERT_TRUE(made.problem.has_value()) << made.error;
  const design::TeamProblem& problem = *made.problem;
  auto priced = [&](const char* resource, std::uint64_t price) {
    std::array<calc::ResourceCounts, 2> prices;
    if (resource) {
      prices[calc::on_body][*p.model.resources.find(resource)] = price * static_cast<std::uint64_t>(calc::price_scale);
    }
    return std::make_shared<const design::PricedTeams>(problem, prices);
  };
  // Teams of exactly 3 bodies with at least one R1 (R0 in [0, 3], R1 in [1, 3]).
  const design::TeamRegion region = {{0, 3}, {1, 3}};
  // The motor at 3: A's side 3 x 3 = 9; reduced costs 5 - 3 = 2 and 6 - 6 = 0, three R1 add 0: 9.
  const auto motor3 = priced("motor", 3);
  // The motor at 1: A's side 3; reduced costs 4 and 4, three bodies add 12: 15.
  const auto motor1 = priced("motor", 1);
  // The eye at 5: A's side 15; reduced costs 0 and 1, the one R1 adds 1: 16 (2 x R0 + R1 costs 16).
  const auto eye5 = priced("eye", 5);
  EXPECT_EQ(motor3->bound(region, 3, 3), 9u);
  EXPECT_EQ(motor1->bound(region, 3, 3), 15u);
  EXPECT_EQ(eye5->bound(region, 3, 3), 16u);

  design::RecentPrices recent;
  recent.remember(priced(nullptr, 0));  // no prices: skipped (they bound nothing but the body count)
  for (const auto& kept : {motor3, motor1, eye5}) recent.remember(kept);
  EXPECT_EQ(recent.closing(region, 3, 3, 16), eye5.get());
  EXPECT_EQ(recent.closing(region, 3, 3, 15), motor1.get());  // the first, oldest, that reaches 15
  EXPECT_EQ(recent.closing(region, 3, 3, 17), nullptr);
  EXPECT_EQ(recent.closing(region, 3, 3, 16, eye5.get()), nullptr);  // the one skipped (the parent's)
  // No team of 3 bodies has at most one body: every priced vector closes it, the first is motor3.
  EXPECT_EQ(recent.closing({{0, 0}, {0, 1}}, 3, 3, 1000), motor3.get());
  // Only the last RecentPrices::kept are kept: eye5 is dropped after that many others.
  for (std::size_t i = 0; i < design::RecentPrices::kept; ++i) recent.remember(motor3);
  EXPECT_EQ(recent.closing(region, 3, 3, 16), nullptr);
}

}  // namespace
}  // namespace iinv
