#pragma once
// An independent numerical check of the squeeze potential: the part is covered by a fine grid of sample points
// (point-in-polygon by ray casting, not the library's clipping or sweep), and for each angle U is the sum of
// |h - median(h)| times the cell area, h the points' heights across the line. The median is the area-bisecting
// offset of the sampled part. Minima of this sampled U on a fine angle grid are the stable angles.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "mems/polygon.hpp"

namespace second_method {

inline bool inside(const std::vector<iinv::mems::Point>& v, const iinv::mems::Point& p) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      in = !in;
  }
  return in;
}

inline std::vector<iinv::mems::Point> grid_points(const std::vector<iinv::mems::Point>& v, int resolution) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : v) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  const double h = std::max(x1 - x0, y1 - y0) / resolution;
  std::vector<iinv::mems::Point> points;
  for (double x = x0 + h / 2; x < x1; x += h)
    for (double y = y0 + h / 2; y < y1; y += h)
      if (inside(v, {x, y})) points.emplace_back(x, y);
  return points;
}

inline double sampled_potential(const std::vector<iinv::mems::Point>& points, double theta) {
  std::vector<double> heights;
  heights.reserve(points.size());
  for (const auto& p : points) heights.push_back(-std::sin(theta) * p.x() + std::cos(theta) * p.y());
  std::nth_element(heights.begin(), heights.begin() + static_cast<long>(heights.size() / 2), heights.end());
  const double median = heights[heights.size() / 2];
  double sum = 0.0;
  for (double h : heights) sum += std::abs(h - median);
  return sum;
}

// Angles in [0, pi) of the local minima of the sampled potential over `steps` angles, refined by a parabola.
inline std::vector<double> sampled_minima(const std::vector<iinv::mems::Point>& polygon, int resolution, int steps) {
  const auto points = grid_points(polygon, resolution);
  std::vector<double> u(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i)
    u[static_cast<std::size_t>(i)] = sampled_potential(points, std::numbers::pi * i / steps);
  std::vector<double> minima;
  for (int i = 0; i < steps; ++i) {
    const double a = u[static_cast<std::size_t>((i + steps - 1) % steps)], b = u[static_cast<std::size_t>(i)],
                 c = u[static_cast<std::size_t>((i + 1) % steps)];
    if (b < a && b <= c) {
      const double shift = 0.5 * (a - c) / (a - 2 * b + c);
      double angle = std::numbers::pi * (i + shift) / steps;
      if (angle < 0) angle += std::numbers::pi;
      minima.push_back(angle);
    }
  }
  return minima;
}

}  // namespace second_method
