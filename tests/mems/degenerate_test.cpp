// Degenerate geometry the invariance property found or the issue reported: equilibria on breakpoints and at 0, edges
// parallel to the line, far offsets and extreme sizes, regular polygons' periods. Expected values by hand or by the
// long-double method (long_double_method.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "long_double_method.hpp"
#include "mems/equilibria.hpp"
#include "mems/part_io.hpp"
#include "mems/planner.hpp"
#include "mems/squeeze_field.hpp"

using namespace iinv::mems;

namespace {
constexpr double pi = std::numbers::pi;
}

TEST(Degenerate, HexagonPotentialAlongAnEdgeDirection) {
  // Circumradius 1, vertices at (+-1, 0): the line y = 0 bisects; U = 2 * integral over the upper trapezoid of y dA
  // = 2 * integral_0^h y (2 - 2y / sqrt 3) dy with h = sqrt(3)/2, = 2 (3/4 - 1/4) = 1. The top and bottom edges are
  // parallel to the line (the old sweep was 0.17 % off here).
  const Polygon hexagon = *validate_polygon(regular_polygon(6, 1.0)).polygon;
  EXPECT_NEAR(squeeze_state(hexagon, 0.0).potential, 1.0, 1e-14);
  EXPECT_NEAR(squeeze_state(hexagon, 1e-9).potential, 1.0, 1e-12);
}

TEST(Degenerate, CornerAgainstAFlushEdgeIsNoGripperMinimum) {
  // Found by the invariance property before the exact breakpoints: this quadrilateral was given a stable angle at
  // pi/2, where one jaw is flush with an edge and the other touches a corner, and the width is monotone through it.
  // The long-double dense method has only the pair (pi/3 unstable, 5 pi/6 stable).
  const std::vector<Point> part{{2, 0}, {std::sqrt(3.0) / 2, 0.5}, {-1, std::sqrt(3.0)}, {-1, 0}};
  const auto analysis = analyse(*validate_polygon(part).polygon, Device::gripper);
  const auto second = long_double_method::gripper_equilibria(convex_hull(part), 720);
  ASSERT_EQ(analysis.equilibria.size(), second.size());
  for (std::size_t i = 0; i < second.size(); ++i) {
    EXPECT_NEAR(analysis.equilibria[i].angle, second[i].angle, 1e-7);
    EXPECT_EQ(analysis.equilibria[i].stable, second[i].stable);
  }
  EXPECT_TRUE(analysis.squeeze_function.has_value()) << analysis.error;
}

TEST(Degenerate, RegularPolygonPeriodsWithoutDuplicateRoots) {
  // Even n: symmetric under a turn of 2 pi / n; odd n: 2 pi / n combined with the line's pi gives pi / n. One stable
  // and one unstable angle per period, so 2 pi / period equilibria on [0, pi) and a one-squeeze plan.
  for (int n : {60, 61, 100}) {
    const auto analysis = analyse(*validate_polygon(regular_polygon(n, 1e-3, 0.0)).polygon, Device::squeeze_field);
    const double period = n % 2 == 0 ? 2 * pi / n : pi / n;
    EXPECT_NEAR(analysis.period, period, 1e-12) << n;
    EXPECT_EQ(analysis.equilibria.size(), static_cast<std::size_t>(std::lround(2 * pi / period))) << n;
    ASSERT_TRUE(analysis.squeeze_function) << analysis.error;
    EXPECT_EQ(plan_orientation(*analysis.squeeze_function).length(), 1u);
  }
}

TEST(Degenerate, EquilibriumAtZeroIsFoundOnce) {
  // A 4 x 2 bar with its long side along x: theta = 0 is stable (a/b = 2 > sqrt(3/2), see equilibria_test) and lies on
  // the period's boundary; it is listed once, as is the unstable angle pi/2, rotated or not.
  for (double phi : {0.0, 1e-9, -1e-9}) {
    const auto analysis =
        analyse(*validate_polygon(transformed(rectangle(4, 2), phi, {0, 0})).polygon, Device::squeeze_field);
    ASSERT_EQ(analysis.equilibria.size(), 2u) << phi;
    for (const Equilibrium& e : analysis.equilibria) {
      const double expected = std::fmod(phi + (e.stable ? pi : 1.5 * pi), pi);
      const double gap = std::abs(e.angle - expected);
      EXPECT_LT(std::min(gap, pi - gap), 1e-9) << phi << " " << e.angle;
    }
  }
}

TEST(Degenerate, FarOffsetsAndExtremeSizes) {
  // A unit square 1e15 from the origin: its vertices are exact doubles, so it is a unit square (area 1, diagonal
  // stable, period pi/2).
  const double far = 1e15;
  const auto square = validate_polygon({{far, far}, {far + 1, far}, {far + 1, far + 1}, {far, far + 1}});
  ASSERT_TRUE(square.polygon) << square.error;
  EXPECT_NEAR(square.polygon->area(), 1.0, 1e-12);
  EXPECT_NEAR(analyse(*square.polygon, Device::squeeze_field).period, pi / 2, 1e-12);
  // Sizes outside [1e-50, 1e50] m are refused, saying why.
  const auto huge = validate_polygon(rectangle(1e300, 1e300));
  ASSERT_FALSE(huge.polygon);
  EXPECT_NE(huge.error.find("largest size"), std::string::npos) << huge.error;
  const auto tiny = validate_polygon(rectangle(1e-60, 1e-60));
  EXPECT_NE(tiny.error.find("smallest size"), std::string::npos) << tiny.error;
  // A bow tie crosses itself (its signed area is zero, which is not the reason to give).
  const auto bow = validate_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_NE(bow.error.find("intersects itself"), std::string::npos) << bow.error;
}

TEST(Degenerate, JsonErrorsHaveLineAndColumn) {
  std::string error;
  EXPECT_FALSE(parse_parts_json("{\"polygon\": [[0, 0],\n [NaN, 1], [1, 0]]}", error));
  EXPECT_EQ(error.substr(0, 4), "2:3:") << error;
  EXPECT_FALSE(parse_parts_json("{\"polygon\": [[0, 0],\n  [1e400, 1], [1, 0]]}", error));
  EXPECT_EQ(error.substr(0, 4), "2:4:") << error;
  const auto parts =
      parse_parts_json("{\"parts\": [\n {\"polygon\": [[0, 0], [1, 0], [0, 1]]},\n  {\"polygon\": []}]}", error);
  ASSERT_TRUE(parts);
  EXPECT_EQ((*parts)[1].line, 3);
  EXPECT_EQ((*parts)[1].column, 4);
}
