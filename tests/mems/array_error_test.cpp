// The array's worst-case discretisation bound (array_error.hpp, docs/mems.md "Discretisation error"): the bound by
// hand for a bar, the continuous wrench against the bisector sweep's moment (a second method), and measured errors
// of the array's wrench against the continuous one at seeded random poses, which must stay below the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mems/actuator_array.hpp"
#include "mems/array_error.hpp"
#include "mems/squeeze_field.hpp"
#include "ratchet_part.hpp"

using namespace iinv::mems;

namespace {

constexpr double pi = std::numbers::pi;

using iinv::mems::testing::ratchet_part;

}  // namespace

TEST(ArrayError, BoundByHandForABar) {
  // 4 x 2 mm bar on 180 x 240 um cells, 10 uN. Cells per unit length of a segment, worst direction:
  // k = sqrt(1/0.18^2 + 1/0.24^2) per mm = 6.9444 per mm. Outline: 4 edges, 3 + length k each: 12 + 12 k = 95.33.
  // R = sqrt(2^2 + 1^2) = 2.2361 mm, cell diagonal 0.3 mm; line cells 3 + 2 (R + 0.3) k = 38.22.
  // Lever max(R, 0.15) = R. Moment bound f R (95.33 + 2 x 38.22) = 10e-6 x 2.2361e-3 x 171.78 = 3.841e-6 N m.
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon bar = *validate_polygon(rectangle(4e-3, 2e-3)).polygon;
  const ArrayErrorBound bound = array_error_bound(array, bar);
  const double k = std::sqrt(1 / (0.18e-3 * 0.18e-3) + 1 / (0.24e-3 * 0.24e-3));
  const double r = std::sqrt(5.0) * 1e-3;
  const double outline = 12 + 12e-3 * k, line = 3 + 2 * (r + 0.3e-3) * k;
  EXPECT_NEAR(bound.boundary_cells, outline, 1e-9);
  EXPECT_NEAR(bound.line_cells, line, 1e-9);
  EXPECT_NEAR(bound.lever, r, 1e-15);
  EXPECT_NEAR(bound.moment, 10e-6 * r * (outline + 2 * line), 1e-15);
  EXPECT_NEAR(bound.force, 10e-6 * (outline + 2 * line), 1e-15);
  EXPECT_NEAR(k, 6944.4, 0.1);  // per metre
  EXPECT_NEAR(bound.moment, 3.841e-6, 1e-9);
}

TEST(ArrayError, ContinuousWrenchIsTheSqueezeMomentWhenTheLineBisects) {
  // Second method: the bisector sweep's moment (squeeze_field.hpp), per unit force density, times f / (w h). A line
  // through the centroid of a centrally symmetric part bisects it, so the force vanishes too.
  const ArrayGeometry array = array_with_cells(11000);
  const double density = 10e-6 / (180e-6 * 240e-6);
  for (const auto& vertices : {rectangle(4e-3, 2e-3), regular_polygon(6, 2e-3, 0.2)}) {
    const Polygon part = *validate_polygon(vertices).polygon;
    for (double angle : {0.0, 0.3, 1.1, 2.0, 2.9}) {
      const Pose pose{array.centre(), 0.7};
      const Wrench wrench = continuous_wrench(array, {angle, 0.0}, outline_at(part, pose), pose.position);
      const double theta = angle - pose.angle;
      EXPECT_NEAR(wrench.moment, density * squeeze_state(part, theta).moment, 1e-15) << angle;
      EXPECT_NEAR(wrench.force.norm(), 0.0, 1e-15) << angle;
    }
  }
}

TEST(ArrayError, MeasuredErrorStaysBelowTheBound) {
  // Seeded random poses (within 1 mm of the line, any angle) and lines, on the standard cells and on cells of half
  // the pitch; plus the bar aligned with the grid with its edges through cell centres (every outline cell errs the
  // same way along an edge). The measured error is the array's wrench minus the continuous one, both exact sums.
  std::mt19937_64 generator(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double scale : {1.0, 0.5}) {
    ArrayGeometry array = array_with_cells(11000);
    array.cell_width *= scale;
    array.cell_height *= scale;
    for (const Polygon& part : {ratchet_part(), *validate_polygon(rectangle(4e-3, 2e-3)).polygon}) {
      const ArrayErrorBound bound = array_error_bound(array, part);
      double largest = 0.0;
      for (int trial = 0; trial < 150; ++trial) {
        const Pose pose{array.centre() + 1e-3 * Point(unit(generator) - 0.5, unit(generator) - 0.5),
                        2 * pi * unit(generator)};
        const SqueezeLine line{pi * unit(generator), 0.0};
        const auto outline = outline_at(part, pose);
        const Wrench discrete = array_wrench(array, line, outline, pose.position);
        const Wrench smooth = continuous_wrench(array, line, outline, pose.position);
        largest = std::max(largest, std::abs(discrete.moment - smooth.moment));
        EXPECT_LE((discrete.force - smooth.force).norm(), bound.force);
      }
      EXPECT_LE(largest, bound.moment);
      EXPECT_GT(largest, 0.0);
    }
  }
  // Grid-aligned bar: centre at a cell corner plus half a cell, so its long edges run through cell centres.
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon bar = *validate_polygon(rectangle(4e-3, 2e-3)).polygon;
  const Pose pose{Point(50 * 180e-6 + 90e-6 + 1e-9, 40 * 240e-6 + 120e-6 + 1e-9), 0.0};
  for (double angle : {0.0, 0.4, pi / 2}) {
    const auto outline = outline_at(bar, pose);
    const SqueezeLine line{angle, 0.0};
    EXPECT_LE(std::abs(array_wrench(array, line, outline, pose.position).moment -
                       continuous_wrench(array, line, outline, pose.position).moment),
              array_error_bound(array, bar).moment);
  }
}
