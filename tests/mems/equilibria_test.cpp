// Equilibria, symmetry periods and plan lengths. Every expected number is derived by hand (the rectangle
// formulas below) or by the independent sampled potential of second_method.hpp, and plans are re-run by brute force.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "mems/equilibria.hpp"
#include "mems/planner.hpp"
#include "second_method.hpp"

using namespace iinv::mems;
constexpr double pi = std::numbers::pi;

namespace {

Polygon make(const std::vector<Point>& vertices) {
  auto result = validate_polygon(vertices);
  EXPECT_TRUE(result.polygon) << result.error;
  return *result.polygon;
}

std::vector<double> angles(const std::vector<Equilibrium>& equilibria, bool stable) {
  std::vector<double> result;
  for (const auto& e : equilibria)
    if (e.stable == stable) result.push_back(e.angle);
  return result;
}

double circular_distance(double a, double b, double period) {
  const double gap = std::fmod(std::abs(a - b), period);
  return std::min(gap, period - gap);
}

// The ratchet-shaped part: a 4 x 3 mm block with three 1 mm saw teeth on its top face (no symmetry), metres.
std::vector<Point> ratchet() {
  return {{0, 0},       {4e-3, 0},    {4e-3, 3e-3}, {3e-3, 4e-3}, {3e-3, 3e-3},
          {2e-3, 4e-3}, {2e-3, 3e-3}, {1e-3, 4e-3}, {1e-3, 3e-3}, {0, 4e-3}};
}

void expect_plan_verified(const Polygon& part, Device device, std::size_t expected_length) {
  const auto analysis = analyse(part, device);
  ASSERT_TRUE(analysis.squeeze_function) << analysis.error;
  const Plan plan = plan_orientation(*analysis.squeeze_function);
  ASSERT_TRUE(plan.exists) << plan.reason;
  EXPECT_EQ(plan.length(), expected_length);
  EXPECT_LE(plan.length(), plan.length_bound);
  const PlanCheck check = verify_plan_brute_force(analysis.model, plan.line_angles, analysis.period, 90, 42, 1e-6);
  EXPECT_TRUE(check.all_agree) << "spread " << check.largest_spread;
  // The brute-force runs end where the planner predicted.
  EXPECT_LT(circular_distance(check.finals.front(), plan.final_orientation, analysis.period), 1e-6);
}

}  // namespace

TEST(Equilibria, LongRectangleSqueezeField) {
  // Rectangle a/b = 2 > sqrt(3/2): from U = 2ab^2 cos t + (2a^3/3) sin^2 t / cos t, U'' (0) = 2a(2a^2/3 - b^2) > 0,
  // so the line along the long axis (theta = 0) is the only stable angle and theta = pi/2 the only unstable one.
  const auto analysis = analyse(make(rectangle(4e-3, 2e-3)), Device::squeeze_field);
  ASSERT_EQ(analysis.equilibria.size(), 2u);
  EXPECT_NEAR(analysis.equilibria[0].angle, 0.0, 1e-9);
  EXPECT_TRUE(analysis.equilibria[0].stable);
  EXPECT_NEAR(analysis.equilibria[1].angle, pi / 2, 1e-9);
  EXPECT_NEAR(analysis.period, pi, 1e-12);
  expect_plan_verified(make(rectangle(4e-3, 2e-3)), Device::squeeze_field, 1);
}

TEST(Equilibria, NearlySquareRectangleSqueezeField) {
  // a/b = r below sqrt(3/2): U' = sin t (-2ab^2 + (2a^3/3)(2 + tan^2 t)) vanishes at tan^2 t = 3/r^2 - 2, which lies
  // in the regime where the line crosses the short sides (tan t < b/a). Stable: t* and pi - t*; unstable 0, pi/2.
  for (double r : {1.05, 1.1, 1.2}) {
    const double expected = std::atan(std::sqrt(3 / (r * r) - 2));
    const auto analysis = analyse(make(rectangle(2e-3 * r, 2e-3)), Device::squeeze_field);
    const auto stable = angles(analysis.equilibria, true);
    const auto unstable = angles(analysis.equilibria, false);
    ASSERT_EQ(stable.size(), 2u) << r;
    EXPECT_NEAR(stable[0], expected, 1e-9) << r;
    EXPECT_NEAR(stable[1], pi - expected, 1e-9) << r;
    ASSERT_EQ(unstable.size(), 2u);
    EXPECT_NEAR(unstable[0], 0.0, 1e-9);
    EXPECT_NEAR(unstable[1], pi / 2, 1e-9);
    // Two stable angles, basins (0, pi/2) and (pi/2, pi) of width pi/2; the first squeeze leaves them
    // min(2t*, pi - 2t*) < pi/2 apart, which one more squeeze collapses: 2 squeezes.
    expect_plan_verified(make(rectangle(2e-3 * r, 2e-3)), Device::squeeze_field, 2);
  }
}

TEST(Equilibria, SquareSqueezeFieldHasDiagonalStable) {
  // Square: U(0) = 2 (a = b = 1) against U(pi/4) = 4 sqrt(2) / 3 = 1.886 from the formula above: the diagonal is
  // stable, the sides unstable, period pi/2 (a quarter turn maps the square to itself), and one squeeze orients it.
  const auto part = make(rectangle(2, 2));
  const auto analysis = analyse(part, Device::squeeze_field);
  EXPECT_NEAR(analysis.period, pi / 2, 1e-12);
  const auto stable = angles(analysis.equilibria, true);
  ASSERT_EQ(stable.size(), 2u);
  EXPECT_NEAR(stable[0], pi / 4, 1e-9);
  EXPECT_NEAR(analysis.equilibria[0].potential, 2.0, 1e-12);
  EXPECT_NEAR(analysis.model.potential(pi / 4), 4 * std::sqrt(2.0) / 3, 1e-12);
  expect_plan_verified(part, Device::squeeze_field, 1);
}

TEST(Equilibria, RectangleGripper) {
  // Width w(t) = 2a|sin t| + 2b|cos t|: minima (kinks) at 0 and pi/2, maxima where tan t = a/b.
  // Basins of width 2 atan(a/b) and pi - 2 atan(a/b); the stable angles are pi/2 apart, so after the first
  // squeeze one more squeeze at the wider basin orients: 2 squeezes (Goldberg's rectangle example).
  const double a = 1.5e-3, b = 1e-3;
  const auto part = make(rectangle(2 * a, 2 * b));
  const auto analysis = analyse(part, Device::gripper);
  const auto stable = angles(analysis.equilibria, true);
  const auto unstable = angles(analysis.equilibria, false);
  ASSERT_EQ(stable.size(), 2u);
  EXPECT_NEAR(stable[0], 0.0, 1e-9);
  EXPECT_NEAR(stable[1], pi / 2, 1e-9);
  ASSERT_EQ(unstable.size(), 2u);
  EXPECT_NEAR(unstable[0], std::atan(a / b), 1e-9);
  EXPECT_NEAR(unstable[1], pi - std::atan(a / b), 1e-9);
  expect_plan_verified(part, Device::gripper, 2);
  // The square: both stable angles coincide up to the quarter-turn symmetry, one squeeze.
  const auto square = make(rectangle(1, 1));
  EXPECT_NEAR(analyse(square, Device::gripper).period, pi / 2, 1e-12);
  expect_plan_verified(square, Device::gripper, 1);
}

TEST(Equilibria, RegularPolygonsMatchTheSampledPotential) {
  // Regular n-gons: period pi/n for odd n and 2pi/n for even n (rotation symmetry 2pi/n combined with the line's pi);
  // one stable angle per period, so one squeeze orients up to symmetry. The stable angle is compared with the
  // minimum of the independently sampled potential (second_method.hpp), accurate to about 2e-3 rad here.
  for (int sides : {3, 5, 6, 8}) {
    const auto vertices = regular_polygon(sides, 1.0, 0.1);
    const auto part = make(vertices);
    const auto analysis = analyse(part, Device::squeeze_field);
    const double period = sides % 2 == 1 ? pi / sides : 2 * pi / sides;
    EXPECT_NEAR(analysis.period, period, 1e-12) << sides;
    ASSERT_TRUE(analysis.squeeze_function) << analysis.error;
    EXPECT_EQ(analysis.squeeze_function->count(), 1u) << sides;
    const auto sampled = second_method::sampled_minima(vertices, 400, 720);
    EXPECT_EQ(sampled.size(), angles(analysis.equilibria, true).size()) << sides;
    for (double e : angles(analysis.equilibria, true)) {
      double nearest = 10;
      for (double s : sampled) nearest = std::min(nearest, circular_distance(e, s, pi));
      EXPECT_LT(nearest, 3e-3) << sides << " at " << e;
    }
    expect_plan_verified(part, Device::squeeze_field, 1);
  }
}

TEST(Equilibria, TrianglesMatchTheSampledPotential) {
  for (const auto& vertices : std::vector<std::vector<Point>>{
           {{0, 0}, {3, 0}, {0, 1}}, {{0, 0}, {2, 0}, {1.6, 1.3}}, {{0, 0}, {1, 0}, {0.5, 0.2}}}) {
    const auto analysis = analyse(make(vertices), Device::squeeze_field);
    const auto stable = angles(analysis.equilibria, true);
    const auto sampled = second_method::sampled_minima(vertices, 400, 720);
    ASSERT_EQ(sampled.size(), stable.size());
    for (double e : stable) {
      double nearest = 10;
      for (double s : sampled) nearest = std::min(nearest, circular_distance(e, s, pi));
      EXPECT_LT(nearest, 3e-3) << e;
    }
  }
}

TEST(Equilibria, RatchetNeedsTwoSqueezes) {
  // The paper's ratchet-shaped part reaches one orientation after two squeezes. Second method: the sampled
  // potential has more than one minimum per pi (so no single squeeze can orient it; the part has no symmetry),
  // and brute force from 180 starts confirms the two-squeeze plan.
  const auto vertices = ratchet();
  const auto part = make(vertices);
  const auto sampled = second_method::sampled_minima(vertices, 400, 720);
  EXPECT_GE(sampled.size(), 2u);
  const auto analysis = analyse(part, Device::squeeze_field);
  EXPECT_EQ(angles(analysis.equilibria, true).size(), sampled.size());
  EXPECT_NEAR(analysis.period, pi, 1e-12);
  expect_plan_verified(part, Device::squeeze_field, 2);
}

TEST(Equilibria, EquilibriaAreRootsOfTheMoment) {
  // To 1e-9 rad: the moment changes sign within 1e-9 of every reported equilibrium.
  const auto part = make(ratchet());
  const auto analysis = analyse(part, Device::squeeze_field);
  for (const auto& e : analysis.equilibria) {
    const double before = analysis.model.slope(e.angle - 1e-9), after = analysis.model.slope(e.angle + 1e-9);
    EXPECT_LE(before * after, 0.0) << e.angle;
    EXPECT_EQ(before < 0.0, e.stable);
  }
}

RC_GTEST_PROP(EquilibriaProperty, RotatingThePartShiftsTheEquilibria, ()) {
  // Rotating the part by phi shifts every equilibrium angle by phi (mod pi): the planner's world convention.
  const int sides = *rc::gen::inRange(3, 9);
  const double phi = *rc::gen::inRange(0, 1000) * 1e-3;
  std::vector<Point> vertices;
  for (int i = 0; i < sides; ++i) {
    const double angle = 2 * pi * i / sides;
    const double radius = 1.0 + 0.3 * std::sin(3.0 * i + 1.0);  // irregular but star-shaped: simple
    vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  const auto base = analyse(*validate_polygon(vertices).polygon, Device::squeeze_field);
  const auto turned =
      analyse(*validate_polygon(transformed(vertices, phi, {0.3, -0.2})).polygon, Device::squeeze_field);
  RC_ASSERT(base.equilibria.size() == turned.equilibria.size());
  for (const auto& e : base.equilibria) {
    bool found = false;
    for (const auto& f : turned.equilibria)
      found = found || (f.stable == e.stable && circular_distance(f.angle, e.angle + phi, pi) < 1e-8);
    RC_ASSERT(found);
  }
}
