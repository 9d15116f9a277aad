// The sorting search (sorting.hpp) on parts whose separation follows by hand from the rectangle formulas of
// equilibria_test.cpp: a rectangle with aspect ratio above sqrt(3/2) has one stable angle, its long axis along the
// line, so after any squeeze its width across the line is its short side.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mems/sorting.hpp"

using namespace iinv::mems;

namespace {

Polygon make(const std::vector<Point>& vertices) { return *validate_polygon(vertices).polygon; }

}  // namespace

TEST(Sorting, OneSqueezeSeparatesRectanglesOfDifferentWidths) {
  // 4 x 2 mm (ratio 2) and 4 x 3 mm (ratio 4/3 > sqrt(3/2) = 1.2247): both end with the long side along the line,
  // widths across it 2 mm and 3 mm, so one squeeze and a slot of 2.5 mm sort them.
  const std::vector<std::pair<std::string, Polygon>> parts{{"wide", make(rectangle(4e-3, 3e-3))},
                                                           {"narrow", make(rectangle(4e-3, 2e-3))}};
  const SortingResult result = find_sorting_program(parts, 0.5e-3);
  ASSERT_TRUE(result.found) << result.reason;
  EXPECT_EQ(result.line_angles.size(), 1u);
  EXPECT_EQ(result.programs_tried, 1u);
  ASSERT_EQ(result.intervals.size(), 2u);
  EXPECT_EQ(result.intervals[0].part, "narrow");
  EXPECT_NEAR(result.intervals[0].narrowest, 2e-3, 1e-9);
  EXPECT_NEAR(result.intervals[0].widest, 2e-3, 1e-9);
  EXPECT_NEAR(result.intervals[1].narrowest, 3e-3, 1e-9);
  ASSERT_EQ(result.gate_widths.size(), 1u);
  EXPECT_NEAR(result.gate_widths[0], 2.5e-3, 1e-9);
}

TEST(Sorting, GateTighterThanEveryProgramCanGiveHasNoProgram) {
  // Every squeeze leaves both rectangles aligned with its line (one stable angle each), so every program ends with
  // widths 2 mm and 3 mm: a gap of exactly 1 mm. A tolerance of 1.5 mm is out of reach for any program; all
  // 1 + 36 + 36^2 programs of up to 3 squeezes (first at 0, later on the 36-angle grid) are tried.
  const std::vector<std::pair<std::string, Polygon>> parts{{"wide", make(rectangle(4e-3, 3e-3))},
                                                           {"narrow", make(rectangle(4e-3, 2e-3))}};
  const SortingResult result = find_sorting_program(parts, 1.5e-3, 3);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.programs_tried, 1u + 36u + 36u * 36u);
  EXPECT_NE(result.reason.find("no program of at most 3"), std::string::npos) << result.reason;
}

TEST(Sorting, SquareAgainstBar) {
  // A 3 x 3 mm square settles with its diagonal along the line (equilibria_test: SquareSqueezeFieldHasDiagonalStable),
  // width across it 3 sqrt(2) = 4.243 mm; the 4 x 2 mm bar 2 mm. Slot at the midpoint, (2 + 3 sqrt(2)) / 2 mm.
  const std::vector<std::pair<std::string, Polygon>> parts{{"square", make(rectangle(3e-3, 3e-3))},
                                                           {"bar", make(rectangle(4e-3, 2e-3))}};
  const SortingResult result = find_sorting_program(parts, 1e-3);
  ASSERT_TRUE(result.found) << result.reason;
  EXPECT_EQ(result.line_angles.size(), 1u);
  ASSERT_EQ(result.intervals.size(), 2u);
  EXPECT_NEAR(result.intervals[1].narrowest, 3e-3 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(result.gate_widths[0], (2e-3 + 3e-3 * std::sqrt(2.0)) / 2, 1e-9);
}

TEST(Sorting, CongruentCopiesCannotBeSeparated) {
  // The same part rotated and moved: from an unknown start the two are indistinguishable to any program, so their
  // width intervals coincide after every program and none exists within the bound.
  const std::vector<Point> ratchet{{0, 0},       {4e-3, 0},    {4e-3, 3e-3}, {3e-3, 4e-3}, {3e-3, 3e-3},
                                   {2e-3, 4e-3}, {2e-3, 3e-3}, {1e-3, 4e-3}, {1e-3, 3e-3}, {0, 4e-3}};
  const std::vector<std::pair<std::string, Polygon>> parts{
      {"ratchet", make(ratchet)}, {"turned copy", make(transformed(ratchet, 1.0, {2e-3, -1e-3}))}};
  const SortingResult result = find_sorting_program(parts, 1e-5, 2);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.programs_tried, 1u + 36u);
  EXPECT_NE(result.reason.find("no program of at most 2"), std::string::npos) << result.reason;
}

TEST(Sorting, NeedsTwoParts) {
  const SortingResult result = find_sorting_program({{"one", make(rectangle(1, 2))}}, 0.1);
  EXPECT_FALSE(result.found);
  EXPECT_NE(result.reason.find("at least two"), std::string::npos);
}
