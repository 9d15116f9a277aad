// The ratchet outliers (docs/mems.md, "Ratchet outliers"): the array holds the ratchet near the continuous field's
// unstable angle theta = pi/2, where its own moment, not the continuous one, decides. The rest is located by a second
// method, a quasi-static scan (the part moved along the line's normal until the array's force vanishes, then the
// array's moment read), and the simulation must end there; from that rest the paper-style plan's second squeeze
// (2.554 rad) goes astray, while the second squeeze found on the array's own rests (3.0219 rad) joins the others.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mems/actuator_array.hpp"
#include "ratchet_part.hpp"

using namespace iinv::mems;

namespace {

constexpr double pi = std::numbers::pi;

using iinv::mems::testing::ratchet_part;

double wrap(double angle) {
  const double wrapped = std::fmod(angle, pi);
  return wrapped < 0.0 ? wrapped + pi : wrapped;
}

// The array's moment at line angle theta (part frame) under the line at angle 0, with the part's centroid moved along
// the line's normal to where the array's force changes sign (bisection over +-1 mm).
double balanced_moment(const ArrayGeometry& array, const Polygon& part, double theta) {
  const auto wrench_at = [&](double y) {
    const Pose pose{array.centre() + Point(0.0, y), -theta};
    return array_wrench(array, {0.0, 0.0}, outline_at(part, pose), pose.position);
  };
  double low = -1e-3, high = 1e-3;
  for (int i = 0; i < 50; ++i) {
    const double middle = 0.5 * (low + high);
    (wrench_at(middle).force.y() > 0.0 ? low : high) = middle;
  }
  return wrench_at(low).moment;
}

}  // namespace

TEST(RatchetRest, TheArrayHoldsTheRatchetNextToItsUnstableAngle) {
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon part = ratchet_part();
  // Second method: theta turns at the rate -moment, so a rest the array holds is a sign change of the balanced moment
  // from - (theta grows) to + (theta shrinks). Scan 1.55 .. 1.59 in steps of 0.5 mrad.
  double rest = -1.0;
  for (int i = 0; i < 80 && rest < 0.0; ++i) {
    const double a = 1.55 + 0.0005 * i, b = a + 0.0005;
    if (balanced_moment(array, part, a) < 0.0 && balanced_moment(array, part, b) > 0.0) rest = 0.5 * (a + b);
  }
  ASSERT_GT(rest, 0.0) << "no rest of the array near pi/2";
  EXPECT_NEAR(rest, pi / 2, 0.01);
  // A start 0.02 rad below pi/2 (inside the band of docs/mems.md) ends there, short of either stable angle (0.40 and
  // 2.56 rad), and is reported unsettled: the continuous potential is concave there.
  const ArrayRun first = simulate_squeeze(array, part, {array.centre(), -(pi / 2 - 0.02)}, {0.0, 0.0});
  const double held = wrap(-first.final_pose.angle);
  EXPECT_NEAR(held, rest, 0.002);
  EXPECT_FALSE(first.settled);
  // From there the continuous plan's second squeeze ends 0.8 rad from where a start outside the band ends; the
  // array-derived one brings both within the array's tolerance (0.31 rad, array_slack) of each other.
  const ArrayRun outside = simulate_squeeze(array, part, {array.centre(), -2.8}, {0.0, 0.0});
  for (const auto& [second, agree] : {std::pair{2.55433, false}, std::pair{3.0219, true}}) {
    const double a = simulate_squeeze(array, part, first.final_pose, {second, 0.0}).final_pose.angle;
    const double b = simulate_squeeze(array, part, outside.final_pose, {second, 0.0}).final_pose.angle;
    const double gap = std::min(wrap(a - b), pi - wrap(a - b));
    EXPECT_EQ(gap < 0.31, agree) << second << ": " << gap;
  }
}
