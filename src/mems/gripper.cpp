// The diameter function of a convex hull (gripper.hpp).
#include "gripper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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
    if (height > support.highest + scale ||
        (std::abs(height - support.highest) <= scale && rate > support.highest_rate)) {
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

std::vector<WidthExtremum> diameter_equilibria(const std::vector<Point>& hull, double zero) {
  constexpr double pi = std::numbers::pi;
  const std::size_t n = hull.size();
  std::vector<double> breakpoints;
  for (std::size_t i = 0; i < n; ++i) {
    const Point edge = hull[(i + 1) % n] - hull[i];
    double angle = std::fmod(std::atan2(edge.y(), edge.x()), pi);
    if (angle < 0.0) angle += pi;
    if (angle >= pi) angle -= pi;
    breakpoints.push_back(angle);
  }
  std::sort(breakpoints.begin(), breakpoints.end());
  // Parallel edges (a rectangle's opposite sides) give one breakpoint; so does an angle just below pi and 0.
  std::vector<double> unique;
  for (double b : breakpoints)
    if (unique.empty() || b - unique.back() > 1e-13) unique.push_back(b);
  if (unique.size() >= 2 && unique.front() + pi - unique.back() <= 1e-13) unique.pop_back();
  const std::size_t m = unique.size();
  // Piece k runs from breakpoint k to k + 1 (the last to the first plus pi); its support vertices, from the middle.
  std::vector<Point> difference(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double low = unique[k], high = k + 1 < m ? unique[k + 1] : unique[0] + pi;
    const double middle = 0.5 * (low + high);
    const Point normal(-std::sin(middle), std::cos(middle));
    std::size_t top = 0, bottom = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (normal.dot(hull[i]) > normal.dot(hull[top])) top = i;
      if (normal.dot(hull[i]) < normal.dot(hull[bottom])) bottom = i;
    }
    difference[k] = hull[top] - hull[bottom];
  }
  auto slope = [&](std::size_t piece, double theta) {
    return -(std::cos(theta) * difference[piece].x() + std::sin(theta) * difference[piece].y());
  };
  auto sign = [zero](double value) { return value > zero ? 1 : value < -zero ? -1 : 0; };
  std::vector<WidthExtremum> extrema;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t previous = (k + m - 1) % m;
    const double at = unique[k];
    // The piece before the first breakpoint is the last one, whose angles run past pi.
    if (sign(slope(previous, k == 0 ? at + pi : at)) < 0 && sign(slope(k, at)) > 0) {
      const Point normal(-std::sin(at), std::cos(at));
      extrema.push_back({at, true, normal.dot(difference[k])});
    }
    const double high = k + 1 < m ? unique[k + 1] : unique[0] + pi;
    if (sign(slope(k, at)) > 0 && sign(slope(k, high)) < 0) {
      // d perpendicular to a - b: theta = direction of (a - b) + pi/2, taken inside the piece.
      double angle = std::atan2(difference[k].y(), difference[k].x()) + pi / 2;
      angle -= pi * std::floor((angle - at) / pi);
      extrema.push_back({std::fmod(angle, pi), false, difference[k].norm()});
    }
  }
  std::sort(extrema.begin(), extrema.end(),
            [](const WidthExtremum& a, const WidthExtremum& b) { return a.angle < b.angle; });
  return extrema;
}

}  // namespace iinv::mems
