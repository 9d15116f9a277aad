#pragma once
/// Planar poses, twists and angle helpers shared by the whole simulator (SI units, radians).
#include <cmath>
#include <numbers>

namespace iinv::sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// Not std::hypot: its overflow-safe scaling made it 28% of a reorientation trial (perf, inside the floor
// friction solver), and planar velocities, impulses and lengths are nowhere near overflow.
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
/// `a` turned by `angle` counter-clockwise.
inline Vec2 rotate(Vec2 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

/// A planar configuration (x, y, theta): position of the centre of mass and heading.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// A planar velocity: linear velocity of the centre of mass and angular rate about z.
struct Twist2 {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;
};

/// The angle reduced to (-pi, pi].
inline double wrap_angle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

inline double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
inline double radians(double degrees_value) { return degrees_value * std::numbers::pi / 180.0; }

}  // namespace iinv::sim
