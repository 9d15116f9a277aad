// The discrete actuator array: the scanline wrench against the every-cell baseline, the broadcast budget by hand,
// and motion that reaches the continuous model's equilibria and executes plans.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mems/actuator_array.hpp"
#include "mems/array_slack.hpp"
#include "mems/equilibria.hpp"
#include "mems/planner.hpp"
#include "ratchet_part.hpp"

using namespace iinv::mems;
constexpr double pi = std::numbers::pi;

namespace {

using iinv::mems::testing::ratchet_part;

double circular_distance(double a, double b, double period) {
  const double gap = std::fmod(std::abs(a - b), period);
  return std::min(gap, period - gap);
}

}  // namespace

TEST(Array, ScanlineMatchesEveryCellBaseline) {
  // Second method: the naive loop decides every cell with the SPMD program itself.
  const ArrayGeometry array = array_with_cells(2000);
  const Polygon part = ratchet_part();
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Pose pose{array.centre() + Point(unit(generator) - 0.5, unit(generator) - 0.5) * 2e-3,
                    unit(generator) * 2 * pi};
    const SqueezeLine line{unit(generator) * pi, (unit(generator) - 0.5) * 2e-3};
    const auto outline = outline_at(part, pose);
    const Wrench fast = array_wrench(array, line, outline, pose.position);
    const Wrench naive = array_wrench_naive(array, line, outline, pose.position);
    EXPECT_EQ(fast.cells_under, naive.cells_under) << trial;
    EXPECT_NEAR((fast.force - naive.force).norm(), 0.0, 1e-15) << trial;
    EXPECT_NEAR(fast.moment, naive.moment, 1e-18) << trial;
  }
}

TEST(Array, OneSidedFieldPushesWithEveryCell) {
  // Line far below the part: every cell under it pushes along -n = (0, -1) with 10 uN; a 3.6 x 2.4 mm rectangle
  // aligned with the grid at a cell corner covers exactly (3.6/0.18) x (2.4/0.24) = 20 x 10 = 200 cell centres.
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon part = *validate_polygon(rectangle(3.6e-3, 2.4e-3)).polygon;
  const Pose pose{Point(50 * 180e-6, 40 * 240e-6), 0.0};
  const Wrench wrench = array_wrench(array, {0.0, -5e-3}, outline_at(part, pose), pose.position);
  EXPECT_EQ(wrench.cells_under, 200);
  EXPECT_NEAR(wrench.force.y(), -200 * 10e-6, 1e-15);
  EXPECT_NEAR(wrench.moment, 0.0, 1e-15);  // symmetric about the centre
}

TEST(Array, BroadcastBudgetByHand) {
  // 100 x 110 cells of 180 x 240 um: diagonal hypot(19.8, 24) mm = 31.113 mm; pitch / diagonal = 5.785e-3 rad, so
  // pi / 5.785e-3 = 543 angle levels -> 10 bits; offsets at half a pitch (90 um) over 31.113 mm: 346.7 levels -> 9
  // bits.
  ArrayGeometry array;
  array.rows = 100;
  array.columns = 110;
  const BroadcastBudget budget = broadcast_budget(array, 2, 1e-2);
  EXPECT_EQ(budget.angle_bits, 10);
  EXPECT_EQ(budget.offset_bits, 9);
  EXPECT_EQ(budget.bits_per_step, 19);
  EXPECT_EQ(budget.total_bits, 38);
  // A tighter plan slack than the array's resolution sets the angle bits: pi / 1e-4 = 31416 levels -> 15 bits.
  EXPECT_EQ(broadcast_budget(array, 3, 1e-4).angle_bits, 15);
  // Round trip: decoding a message moves the line by at most half a level.
  const SqueezeLine line{1.234, 2.5e-3};
  const SqueezeLine decoded = decode_line(array, budget, encode_line(array, budget, line));
  EXPECT_LE(std::abs(decoded.angle - line.angle), budget.angle_resolution);
  EXPECT_LE(std::abs(decoded.offset - line.offset), budget.offset_resolution);
}

TEST(Array, DiscreteArrayReachesTheContinuousEquilibrium) {
  // A 4 x 2 mm rectangle: continuous stable angle 0 (line along the long axis, hand derivation in equilibria_test).
  // On the array the part should come within a tolerance tied to the cell size: one cell pitch over the part's
  // half length, 0.24 / 2 = 0.12 rad, and its centroid within a pitch of the line.
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon part = *validate_polygon(rectangle(4e-3, 2e-3)).polygon;
  // The tolerance is the array's derived angular error for this part (array_slack.hpp): 0.040 rad.
  const double angle_error = array_angle_error(array, part, analyse(part, Device::squeeze_field)).angle;
  for (double start : {0.6, -0.9, 2.0}) {
    const Pose pose{array.centre() + Point(0.4e-3, -0.7e-3), start};
    const SqueezeLine line{0.3, 0.0};
    const ArrayRun run = simulate_squeeze(array, part, pose, line);
    EXPECT_FALSE(run.left_the_array);
    EXPECT_LT(circular_distance(line.angle - run.final_pose.angle, 0.0, pi), angle_error) << start;
    const Point normal(-std::sin(line.angle), std::cos(line.angle));
    EXPECT_LT(std::abs(normal.dot(run.final_pose.position - array.centre())), 240e-6) << start;
  }
}

TEST(Array, RatchetPlanOrientsFromRandomStarts) {
  // The paper's experiment: the ratchet from random starts ends in one orientation after its two squeezes
  // (plan from the continuous model, verified by brute force in equilibria_test). Spread tolerance: 0.12 rad as above.
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon part = ratchet_part();
  // Slack: the array's angular error for this part (array_slack.hpp, docs/mems.md); the plan must stay two squeezes.
  const double slack = array_angle_error(array, part, analyse(part, Device::squeeze_field)).angle;
  const Plan plan = plan_orientation(part, Device::squeeze_field, slack);
  ASSERT_TRUE(plan.exists);
  ASSERT_EQ(plan.length(), 2u);
  std::mt19937_64 generator(2024);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi);
  std::vector<double> finals;
  for (int trial = 0; trial < 6; ++trial) {
    Pose pose{array.centre(), angle(generator)};
    for (double alpha : plan.line_angles) pose = simulate_squeeze(array, part, pose, {alpha, 0.0}).final_pose;
    finals.push_back(pose.angle);
  }
  for (double f : finals) EXPECT_LT(circular_distance(f, finals.front(), pi), 2 * slack);
  // And they agree with the planner's prediction within the array's angular error.
  EXPECT_LT(circular_distance(finals.front(), plan.final_orientation, pi), slack);
}

TEST(Array, AngleErrorByHand) {
  // 4 x 2 mm bar on 180 x 240 um cells (wh = 4.32e-8 m^2): edge midpoints at 1 mm (twice) and 2 mm (twice) from the
  // centroid; chord bound 2R = 2 sqrt(5) mm, half of it squared 5e-6 m^2. Variance (wh)^2/12 (2 (1e-3)^2 + 2 (2e-3)^2)
  // + 8 (wh)^2/12 5e-6; stiffness U''(0) = 2a(2a^2/3 - b^2) with a = 2, b = 1 mm (equilibria_test) = 6.667 mm^3.
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon bar = *validate_polygon(rectangle(4e-3, 2e-3)).polygon;
  const auto error = array_angle_error(array, bar, analyse(bar, Device::squeeze_field));
  const double wh = 180e-6 * 240e-6;
  const double variance = wh * wh / 12 * (2 * 1e-6 + 2 * 4e-6) + 8 * wh * wh / 12 * 5e-6;
  EXPECT_NEAR(error.moment_error, 3 * std::sqrt(variance), 1e-15);
  EXPECT_NEAR(error.stiffness, 2 * 2e-3 * (2 * 4e-6 / 3 - 1e-6), 1e-13);
  EXPECT_NEAR(error.angle, 3 * std::sqrt(variance) / (2 * 2e-3 * (2 * 4e-6 / 3 - 1e-6)), 1e-6);
}
