// Invariance of the equilibria, their stability and the plan length under rotation, translation, uniform scaling,
// the choice of the first vertex and the orientation of the input, on random simple polygons with degenerate
// geometry on purpose (vertices on a few directions, so that edges are parallel to each other and to the line at
// exact multiples of the edge angles); and agreement with the long-double dense method (long_double_method.hpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "long_double_method.hpp"
#include "mems/equilibria.hpp"
#include "mems/planner.hpp"
#include "random_parts.hpp"

using namespace iinv::mems;
using iinv::mems::testing::random_part;

namespace {

constexpr double pi = std::numbers::pi;

double circular_distance(double a, double b, double period) {
  const double gap = std::fmod(std::abs(a - b), period);
  return std::min(gap, period - gap);
}

// Rotation by any angle, half the time an exact multiple of an edge's direction (an edge then lies along the line at
// theta = 0), then uniform scaling by 1e-6 .. 1e6, a translation up to 1e3 sizes, a new first vertex, reversal.
struct Pose {
  double rotation = 0.0, scale = 1.0;
  Point translation = Point::Zero();
  std::size_t first = 0;
  bool reversed = false;
};

std::vector<Point> posed(const std::vector<Point>& vertices, const Pose& pose) {
  std::vector<Point> result;
  const double c = std::cos(pose.rotation), s = std::sin(pose.rotation);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Point& p = vertices[(i + pose.first) % vertices.size()];
    result.push_back(pose.scale * Point(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + pose.translation);
  }
  if (pose.reversed) std::reverse(result.begin(), result.end());
  return result;
}

Pose random_pose(const std::vector<Point>& vertices, double size) {
  Pose pose;
  if (*rc::gen::arbitrary<bool>()) {
    const std::size_t edge = *rc::gen::inRange<std::size_t>(0, vertices.size());
    const Point d = vertices[(edge + 1) % vertices.size()] - vertices[edge];
    pose.rotation = -std::atan2(d.y(), d.x()) + *rc::gen::inRange(-2, 3) * (pi / 2);
  } else {
    pose.rotation = *rc::gen::inRange(-1 << 20, 1 << 20) * (pi / (1 << 20));
  }
  pose.scale = std::pow(10.0, *rc::gen::inRange(-600, 601) / 100.0);
  pose.translation = pose.scale * size * Point(*rc::gen::inRange(-1000, 1001), *rc::gen::inRange(-1000, 1001));
  pose.first = *rc::gen::inRange<std::size_t>(0, vertices.size());
  pose.reversed = *rc::gen::arbitrary<bool>();
  return pose;
}

std::string describe(const std::vector<Point>& vertices) {
  std::ostringstream out;
  out.precision(17);
  for (const Point& p : vertices) out << "(" << p.x() << ", " << p.y() << ") ";
  return out.str();
}

std::string describe(const std::vector<Equilibrium>& equilibria) {
  std::ostringstream out;
  out.precision(12);
  for (const Equilibrium& e : equilibria) out << (e.stable ? "S" : "u") << e.angle << " ";
  return out.str();
}

void check_device(const std::vector<Point>& vertices, Device device) {
  RC_LOG() << "part " << describe(vertices) << "\n";
  const auto base_result = validate_polygon(vertices);
  RC_PRE(base_result.polygon.has_value());
  // Slivers are left out: their angles are ill-conditioned in the input's own rounding (a translation by 1e3 sizes
  // moves an equilibrium of a part 1e-4 thick by ~1e-9 rad), which no method can undo.
  const double radius = base_result.polygon->radius();
  RC_PRE(base_result.polygon->area() >= 0.05 * radius * radius);
  const DeviceAnalysis base = analyse(*base_result.polygon, device);
  // The second method agrees on every equilibrium and its stability (to 1e-7 rad: its bisection and golden section).
  const auto& part = base_result.polygon->vertices();
  const auto second = device == Device::squeeze_field ? long_double_method::squeeze_equilibria(part, 720)
                                                      : long_double_method::gripper_equilibria(convex_hull(part), 720);
  RC_LOG() << "first method " << describe(base.equilibria) << "\nsecond method ";
  for (const auto& root : second) RC_LOG() << (root.stable ? "S" : "u") << root.angle << " ";
  RC_LOG() << "\n";
  // Every root of the dense method is one of the first method's; a root only the first method has (a shallow pair the
  // grid of pi / 720 does not resolve) must be genuine: in long double the potential is above it on both sides (below,
  // for an unstable one) at a quarter of the distance to its nearest neighbour.
  for (const auto& root : second) {
    const bool found = std::any_of(base.equilibria.begin(), base.equilibria.end(), [&](const Equilibrium& e) {
      return e.stable == root.stable && circular_distance(e.angle, root.angle, pi) < 1e-7;
    });
    RC_ASSERT(found);
  }
  const auto centred = long_double_method::centred(device == Device::squeeze_field ? part : convex_hull(part));
  for (std::size_t i = 0; i < base.equilibria.size(); ++i) {
    const Equilibrium& e = base.equilibria[i];
    const bool in_second = std::any_of(second.begin(), second.end(), [&](const long_double_method::Root& root) {
      return circular_distance(e.angle, root.angle, pi) < 1e-7;
    });
    if (in_second) continue;
    double gap = pi;
    for (std::size_t j = 0; j < base.equilibria.size(); ++j)
      if (j != i) gap = std::min(gap, circular_distance(e.angle, base.equilibria[j].angle, pi));
    RC_LOG() << "only the first method has " << e.angle << ", nearest neighbour " << gap << " away\n";
    const double delta = std::min(gap / 4, 1e-4);
    const double sign = e.stable ? 1.0 : -1.0;
    if (device == Device::squeeze_field) {
      long double area = 0;
      for (std::size_t k = 0; k < centred.size(); ++k)
        area +=
            (centred[k].x * centred[(k + 1) % centred.size()].y - centred[k].y * centred[(k + 1) % centred.size()].x) /
            2;
      RC_ASSERT(sign * long_double_method::squeeze_moment(centred, area, e.angle - delta) < 0);
      RC_ASSERT(sign * long_double_method::squeeze_moment(centred, area, e.angle + delta) > 0);
    } else {
      const long double here = long_double_method::width(centred, e.angle);
      RC_ASSERT(sign * (long_double_method::width(centred, e.angle - delta) - here) > 0);
      RC_ASSERT(sign * (long_double_method::width(centred, e.angle + delta) - here) > 0);
    }
  }
  // Invariance under a random pose.
  const Pose pose = random_pose(vertices, radius);
  const auto moved_result = validate_polygon(posed(vertices, pose));
  RC_ASSERT(moved_result.polygon.has_value());
  const DeviceAnalysis moved = analyse(*moved_result.polygon, device);
  RC_LOG() << "rotation " << pose.rotation << " scale " << pose.scale << " first " << pose.first << " reversed "
           << pose.reversed << "\nmoved " << describe(moved.equilibria) << "\n";
  RC_ASSERT(moved.equilibria.size() == base.equilibria.size());
  const double power = device == Device::squeeze_field ? 3.0 : 1.0;
  for (const Equilibrium& e : base.equilibria) {
    const bool found = std::any_of(moved.equilibria.begin(), moved.equilibria.end(), [&](const Equilibrium& f) {
      return f.stable == e.stable && circular_distance(f.angle, e.angle + pose.rotation, pi) < 1e-8 &&
             std::abs(f.potential - e.potential * std::pow(pose.scale, power)) <= 1e-9 * std::abs(f.potential);
    });
    RC_ASSERT(found);
  }
  RC_ASSERT(std::abs(moved.period - base.period) < 1e-9);
  RC_ASSERT(moved.squeeze_function.has_value() == base.squeeze_function.has_value());
  if (base.squeeze_function) {
    const Plan plan = plan_orientation(*base.squeeze_function), moved_plan = plan_orientation(*moved.squeeze_function);
    RC_ASSERT(plan.exists == moved_plan.exists);
    RC_ASSERT(plan.length() == moved_plan.length());
  }
}

}  // namespace

RC_GTEST_PROP(InvarianceProperty, SqueezeFieldIsPoseAndScaleInvariant, ()) {
  check_device(random_part(), Device::squeeze_field);
}

RC_GTEST_PROP(InvarianceProperty, GripperIsPoseAndScaleInvariant, ()) { check_device(random_part(), Device::gripper); }
