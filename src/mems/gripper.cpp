// The diameter function of a convex hull (gripper.hpp).
#include "gripper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iinv::mems {
namespace {

struct Support {
  double highest = -std::numeric_limits<double>::infinity();
  double lowest = std::numeric_limits<double>::infinity();
  double highest_rate = 0.0;  // d(n.v)/dtheta = -d.v for the vertex attaining the maximum
  double lowest_rate = 0.0;
};

Support supports(const std::vector<Point>& hull, double theta) {
  const Point direction(std::cos(theta), std::sin(theta));
  const Point normal(-direction.y(), direction.x());
  Support support;
  // Ties (a jaw flush with an edge) are broken toward the vertex that leads as theta grows: the right derivative.
  double size = 0.0;
  for (const Point& vertex : hull) size = std::max(size, (vertex - hull.front()).norm());
  const double scale = 1e-12 * size;
  for (const Point& vertex : hull) {
    const double height = normal.dot(vertex);
    const double rate = -direction.dot(vertex);
    if (height > support.highest + scale || (std::abs(height - support.highest) <= scale && rate > support.highest_rate)) {
      support.highest = std::max(height, support.highest);
      support.highest_rate = rate;
    }
    if (height < support.lowest - scale || (std::abs(height - support.lowest) <= scale && rate < support.lowest_rate)) {
      support.lowest = std::min(height, support.lowest);
      support.lowest_rate = rate;
    }
  }
  return support;
}

}  // namespace

double diameter(const std::vector<Point>& hull, double theta) {
  const Support support = supports(hull, theta);
  return support.highest - support.lowest;
}

double diameter_slope(const std::vector<Point>& hull, double theta) {
  const Support support = supports(hull, theta);
  return support.highest_rate - support.lowest_rate;
}

}  // namespace iinv::mems
