// Polygon validation and basic geometry, with numbers computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "mems/polygon.hpp"
#include "mems/squeeze_field.hpp"

using namespace iinv::mems;

TEST(Polygon, AreaAndCentroidOfAnLShape) {
  // L shape = 2x1 bar plus 1x1 square on its left end: area 3; centroid by parts
  // ((1, 0.5) * 2 + (0.5, 1.5) * 1) / 3 = (2.5/3, 2.5/3).
  auto result = validate_polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  ASSERT_TRUE(result.polygon) << result.error;
  EXPECT_NEAR(result.polygon->area(), 3.0, 1e-15);
  EXPECT_NEAR(result.polygon->centroid().x(), 2.5 / 3, 1e-15);
  EXPECT_NEAR(result.polygon->centroid().y(), 2.5 / 3, 1e-15);
}

TEST(Polygon, ClockwiseIsReversedAndReported) {
  auto result = validate_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  ASSERT_TRUE(result.polygon);
  EXPECT_NEAR(result.polygon->area(), 1.0, 1e-15);
  ASSERT_EQ(result.normalisations.size(), 1u);
  EXPECT_NE(result.normalisations[0].find("clockwise"), std::string::npos);
}

TEST(Polygon, RepeatedAndCollinearVerticesAreRemoved) {
  // A unit square with a repeated vertex, a midpoint on an edge and a closing copy of the first vertex.
  auto result = validate_polygon({{0, 0}, {0.5, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}});
  ASSERT_TRUE(result.polygon);
  EXPECT_EQ(result.polygon->size(), 4u);
  EXPECT_EQ(result.normalisations.size(), 2u);
}

TEST(Polygon, RejectsBadInput) {
  EXPECT_FALSE(validate_polygon({{0, 0}, {1, 0}}).polygon);
  EXPECT_FALSE(validate_polygon({{0, 0}, {1, 1}, {2, 2}}).polygon);                  // zero area
  EXPECT_FALSE(validate_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).polygon);          // bow tie
  EXPECT_FALSE(validate_polygon({{0, 0}, {NAN, 0}, {1, 1}}).polygon);                // not finite
  EXPECT_FALSE(validate_polygon({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}).polygon);  // touches itself
  EXPECT_FALSE(validate_polygon({}).polygon);
}

TEST(Polygon, ClipAndHull) {
  // Clipping the unit square below y = 0.25 leaves a 1 x 0.25 strip.
  auto square = rectangle(1, 1);
  auto strip = clip_below(square, {0, 1}, -0.25);
  EXPECT_NEAR(signed_area(strip), 0.25, 1e-15);
  // The hull of an L shape adds the triangle (2,1)-(1,2)-(1,1) of area 0.5: 3.5.
  auto hull = convex_hull({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_EQ(hull.size(), 5u);
  EXPECT_NEAR(signed_area(hull), 3.5, 1e-15);
}

TEST(Polygon, PolarMomentOfARectangle) {
  // J = A (w^2 + h^2) / 12 for a w x h rectangle: 6 * (9 + 4) / 12 = 6.5.
  auto result = validate_polygon(rectangle(3, 2));
  EXPECT_NEAR(result.polygon->polar_moment(), 6.5, 1e-12);
}

TEST(SqueezeField, BisectingOffsetAndPotentialOfARectangle) {
  // Rectangle [-a, a] x [-b, b], line through the centre at small theta crossing the short sides:
  // U = 2 a b^2 cos(theta) + (2 a^3 / 3) sin^2(theta) / cos(theta)   (integrate |y cos - x sin| over y, then x).
  const double a = 2.0, b = 1.0;
  auto part = *validate_polygon(transformed(rectangle(2 * a, 2 * b), 0.0, {5.0, -3.0})).polygon;
  for (double theta : {0.0, 0.1, 0.3, 0.4}) {
    auto state = squeeze_state(part, theta);
    const double expected =
        2 * a * b * b * std::cos(theta) + (2 * a * a * a / 3) * std::pow(std::sin(theta), 2) / std::cos(theta);
    EXPECT_NEAR(state.potential, expected, 1e-12) << theta;
    EXPECT_NEAR(state.area_below, 4.0, 1e-12);
    // The bisecting line passes through the centre (5, -3): c = n . (5, -3).
    EXPECT_NEAR(state.offset, -std::sin(theta) * 5 + std::cos(theta) * -3, 1e-12);
    // dU/dtheta = sin(theta) (-2 a b^2 + (2 a^3 / 3)(2 + tan^2 theta)), differentiating the line above.
    const double slope = std::sin(theta) * (-2 * a * b * b + (2 * a * a * a / 3) * (2 + std::pow(std::tan(theta), 2)));
    EXPECT_NEAR(state.moment, slope, 1e-12) << theta;
  }
}

TEST(SqueezeField, ForceVanishesOnlyAtTheBisector) {
  auto part = *validate_polygon(rectangle(2, 1)).polygon;
  // A horizontal line 0.25 above the centre: below 0.75 * 2 = 1.5, above 0.5: force (1.5 - 0.5) n = (0, 1).
  auto force = squeeze_force(part, 0.0, 0.25);
  EXPECT_NEAR(force.x(), 0.0, 1e-15);
  EXPECT_NEAR(force.y(), 1.0, 1e-15);
}
