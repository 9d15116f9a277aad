#pragma once
// A second method for the equilibria, independent of the library's breakpoint analysis: dense sampling in long
// double. The squeeze field's moment M = (A/2) d.(c_below - c_above) is computed by clipping the part at the
// bisecting offset, which is solved exactly on the slab between two vertex heights where the area below is a
// quadratic (fitted through three clipped areas); the gripper's width is max - min of the vertices' heights.
// Equilibria are sign changes of M (squeeze) or of the width's difference quotient (gripper) on a grid of `steps`
// angles, refined by bisection (squeeze) or golden section (gripper) in long double.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "mems/polygon.hpp"

namespace long_double_method {

using Real = long double;
struct P {
  Real x, y;
};
constexpr Real pi = std::numbers::pi_v<long double>;

inline std::vector<P> centred(const std::vector<iinv::mems::Point>& vertices) {
  Real area2 = 0, cx = 0, cy = 0;
  std::vector<P> v;
  for (const auto& p : vertices) v.push_back({p.x(), p.y()});
  const P o = v.front();
  for (auto& p : v) p = {p.x - o.x, p.y - o.y};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P a = v[i], b = v[(i + 1) % v.size()];
    const Real c = a.x * b.y - a.y * b.x;
    area2 += c;
    cx += c * (a.x + b.x);
    cy += c * (a.y + b.y);
  }
  cx /= 3 * area2;
  cy /= 3 * area2;
  for (auto& p : v) p = {p.x - cx, p.y - cy};
  return v;
}

// Area (signed, counter-clockwise positive) and first moment of the part where n.p < c.
struct Below {
  Real area = 0, mx = 0, my = 0;
};
inline Below below(const std::vector<P>& v, Real nx, Real ny, Real c) {
  std::vector<P> clipped;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P a = v[i], b = v[(i + 1) % v.size()];
    const Real sa = nx * a.x + ny * a.y - c, sb = nx * b.x + ny * b.y - c;
    if (sa <= 0) clipped.push_back(a);
    if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) {
      const Real t = sa / (sa - sb);
      clipped.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  Below result;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const P a = clipped[i], b = clipped[(i + 1) % clipped.size()];
    const Real k = a.x * b.y - a.y * b.x;
    result.area += k / 2;
    result.mx += k * (a.x + b.x) / 6;
    result.my += k * (a.y + b.y) / 6;
  }
  return result;
}

// The moment dU/dtheta at theta (part centred at its centroid).
inline Real squeeze_moment(const std::vector<P>& v, Real total_area, Real theta) {
  const Real nx = -std::sin(theta), ny = std::cos(theta);
  std::vector<Real> heights;
  for (const P& p : v) heights.push_back(nx * p.x + ny * p.y);
  std::sort(heights.begin(), heights.end());
  const Real half = total_area / 2;
  std::size_t k = 0;
  while (k + 2 < heights.size() && below(v, nx, ny, heights[k + 1]).area < half) ++k;
  const Real lo = heights[k], hi = heights[k + 1], mid = (lo + hi) / 2;
  const Real a0 = below(v, nx, ny, lo).area, am = below(v, nx, ny, mid).area, a1 = below(v, nx, ny, hi).area;
  // area(lo + s h) = a0 + p s + q s^2 on the slab, s in [0, 1].
  const Real q = 2 * (a0 + a1 - 2 * am), p = a1 - a0 - q;
  Real s;
  if (std::abs(q) < 1e-30L * std::max<Real>(std::abs(p), 1)) {
    s = (half - a0) / p;
  } else {
    const Real disc = std::max<Real>(0, p * p + 4 * q * (half - a0));
    s = 2 * (half - a0) / (p + std::sqrt(disc));
  }
  const Real c = lo + std::clamp<Real>(s, 0, 1) * (hi - lo);
  const Below b = below(v, nx, ny, c);
  // Centroid at the origin: first moment above = -first moment below; M = (A/2) d.(S_b/A_b - S_a/A_a) = 2 d.S_b.
  return 2 * (std::cos(theta) * b.mx + std::sin(theta) * b.my);
}

inline Real width(const std::vector<P>& v, Real theta) {
  const Real nx = -std::sin(theta), ny = std::cos(theta);
  Real high = -1e300L, low = 1e300L;
  for (const P& p : v) {
    high = std::max(high, nx * p.x + ny * p.y);
    low = std::min(low, nx * p.x + ny * p.y);
  }
  return high - low;
}

struct Root {
  double angle;
  bool stable;
};

inline std::vector<Root> squeeze_equilibria(const std::vector<iinv::mems::Point>& vertices, int steps) {
  const auto v = centred(vertices);
  Real area = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    area += (v[i].x * v[(i + 1) % v.size()].y - v[i].y * v[(i + 1) % v.size()].x) / 2;
  std::vector<Real> m(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) m[static_cast<std::size_t>(i)] = squeeze_moment(v, area, pi * i / steps);
  std::vector<Root> roots;
  for (int i = 0; i < steps; ++i) {
    Real a = pi * i / steps, b = pi * (i + 1) / steps;
    const Real ma = m[static_cast<std::size_t>(i)], mb = m[static_cast<std::size_t>((i + 1) % steps)];
    if ((ma < 0) == (mb < 0)) continue;
    for (int k = 0; k < 60; ++k) {
      const Real c = (a + b) / 2;
      if ((squeeze_moment(v, area, c) < 0) == (ma < 0)) a = c;
      else b = c;
    }
    roots.push_back({static_cast<double>(std::fmod((a + b) / 2, pi)), ma < 0});
  }
  return roots;
}

inline std::vector<Root> gripper_equilibria(const std::vector<iinv::mems::Point>& vertices, int steps) {
  const auto v = centred(vertices);
  std::vector<Real> w(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) w[static_cast<std::size_t>(i)] = width(v, pi * i / steps);
  std::vector<Root> roots;
  for (int i = 0; i < steps; ++i) {
    const Real before = w[static_cast<std::size_t>((i + steps - 1) % steps)], here = w[static_cast<std::size_t>(i)],
               after = w[static_cast<std::size_t>((i + 1) % steps)];
    const bool minimum = here < before && here <= after, maximum = here > before && here >= after;
    if (!minimum && !maximum) continue;
    const Real sign = minimum ? 1 : -1, ratio = (std::sqrt(5.0L) - 1) / 2;
    Real a = pi * (i - 1) / steps, b = pi * (i + 1) / steps;
    for (int k = 0; k < 80; ++k) {
      const Real x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
      if (sign * width(v, x1) < sign * width(v, x2)) b = x2;
      else a = x1;
    }
    Real angle = std::fmod((a + b) / 2, pi);
    if (angle < 0) angle += pi;
    roots.push_back({static_cast<double>(angle), minimum});
  }
  return roots;
}

}  // namespace long_double_method
