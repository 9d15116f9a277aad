// The array's settle criterion (actuator_array.hpp, MotionSettings): a quiet window is not enough; the part must
// also sit where the continuous potential is convex. A part made to creep slowly (a tiny speed scale, so every
// window is quiet) must not be stopped in the concave region around an unstable equilibrium, and is stopped at the
// first window check after min_steps in the convex region around a stable one. Convexity is checked with the
// long-double second method (long_double_method.hpp), not with the library's moment.
#include <gtest/gtest.h>

#include <numbers>

#include "long_double_method.hpp"
#include "mems/actuator_array.hpp"

using namespace iinv::mems;

namespace {

constexpr double pi = std::numbers::pi;

// dM/dtheta of the squeeze field on the part at line angle theta (part frame), central difference in long double.
long double curvature(const Polygon& part, double theta) {
  const auto centred = long_double_method::centred(part.vertices());
  long double area = 0;
  for (std::size_t k = 0; k < centred.size(); ++k)
    area +=
        (centred[k].x * centred[(k + 1) % centred.size()].y - centred[k].y * centred[(k + 1) % centred.size()].x) / 2;
  const long double h = 1e-4L;
  return long_double_method::squeeze_moment(centred, area, theta + h) -
         long_double_method::squeeze_moment(centred, area, theta - h);
}

ArrayRun creep(const Polygon& part, double theta) {
  const ArrayGeometry array = array_with_cells(11000);
  MotionSettings settings;
  settings.speed_scale = 1e-9;  // 1 nm/s under a one-sided field: every 200-step window is far below 1e-4 rad
  settings.max_steps = 3000;
  const SqueezeLine line{0.0, 0.0};
  return simulate_squeeze(array, part, {array.centre(), line.angle - theta}, line, settings);
}

}  // namespace

TEST(Settle, CreepingNearAnUnstableAngleIsNeverTakenForRest) {
  // The 4 x 2 mm bar: theta = pi/2 (line across the long axis) is unstable (equilibria_test), and 0.15 rad from it
  // the potential is still concave (second method below). The part creeps, every window is quiet, yet it must run to
  // max_steps unsettled.
  const Polygon bar = *validate_polygon(rectangle(4e-3, 2e-3)).polygon;
  for (double theta : {pi / 2 - 0.15, pi / 2 + 0.05, pi / 2 - 1e-3}) {
    ASSERT_LT(curvature(bar, theta), 0.0L) << theta;
    const ArrayRun run = creep(bar, theta);
    EXPECT_FALSE(run.settled) << theta;
    EXPECT_EQ(run.steps, 3000) << theta;
  }
}

TEST(Settle, CreepingNearAStableAngleIsRestAfterMinSteps) {
  // The control: the same creep where the potential is convex (near the stable theta = 0) is taken for rest at the
  // first window boundary at or after min_steps = 1500, which is a multiple of the 200-step window: step 1600.
  const Polygon bar = *validate_polygon(rectangle(4e-3, 2e-3)).polygon;
  for (double theta : {0.1, -0.2}) {
    ASSERT_GT(curvature(bar, theta), 0.0L) << theta;
    const ArrayRun run = creep(bar, theta);
    EXPECT_TRUE(run.settled) << theta;
    EXPECT_EQ(run.steps, 1600) << theta;
  }
}
