#include "sim/physics/floor_friction.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

namespace iinv::sim {

std::vector<PressurePoint> uniform_rectangle_pressure(double width, double length, int samples_x, int samples_y) {
  if (samples_x < 1 || samples_y < 1 || !(width > 0.0) || !(length > 0.0))
    throw std::invalid_argument("uniform_rectangle_pressure: sizes and sample counts must be positive");
  std::vector<PressurePoint> points;
  const double share = 1.0 / (static_cast<double>(samples_x) * static_cast<double>(samples_y));
  for (int i = 0; i < samples_x; ++i)
    for (int j = 0; j < samples_y; ++j)
      points.push_back({{(-0.5 + (i + 0.5) / samples_x) * width, (-0.5 + (j + 0.5) / samples_y) * length}, share});
  return points;
}

FootprintFriction::FootprintFriction(btRigidBody* body, double friction_coefficient, double gravity,
                                     std::vector<PressurePoint> points, int iterations)
    : body_(body),
      friction_coefficient_(friction_coefficient),
      gravity_(gravity),
      points_(std::move(points)),
      iterations_(iterations),
      impulses_(points_.size()) {}

void FootprintFriction::begin_step(double time_step) {
  for (auto& impulse : impulses_) impulse = {};
  iterate(time_step);
}

void FootprintFriction::finish_step(double time_step) { iterate(time_step); }

namespace {
struct EffectiveMass {
  double k11 = 0.0, k22 = 0.0, k12 = 0.0, determinant = 1.0;
};
}  // namespace

void FootprintFriction::iterate(double time_step) {
  const double inverse_mass = body_->getInvMass();
  if (inverse_mass <= 0.0) return;
  const double inverse_inertia = body_->getInvInertiaTensorWorld()[2][2];
  const double weight = gravity_ / inverse_mass;
  const double heading = planar_heading();

  Vec2 velocity{body_->getLinearVelocity().x(), body_->getLinearVelocity().y()};
  double omega = body_->getAngularVelocity().z();
  const std::size_t count = points_.size();
  std::vector<Vec2> arms(count);
  // Each point's effective inverse mass K = (1/m) I + (1/I) r_perp r_perp^T depends only on its arm, which
  // stays put through the sweeps: computed once here rather than in each of them.
  std::vector<EffectiveMass> masses(count);
  for (std::size_t i = 0; i < count; ++i) {
    arms[i] = rotate(points_[i].local, heading);
    const Vec2 r = arms[i];
    EffectiveMass& k = masses[i];
    k.k11 = inverse_mass + inverse_inertia * r.y * r.y;
    k.k22 = inverse_mass + inverse_inertia * r.x * r.x;
    k.k12 = -inverse_inertia * r.x * r.y;
    k.determinant = k.k11 * k.k22 - k.k12 * k.k12;
  }

  for (int iteration = 0; iteration < iterations_; ++iteration) {
    // Alternate the sweep direction: Gauss-Seidel's ordering bias cancels to first order, which keeps a
    // symmetric push symmetric.
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = iteration % 2 == 0 ? k : count - 1 - k;
      const Vec2 r = arms[i];
      const double capacity = friction_coefficient_ * weight * points_[i].load_share * time_step;
      const Vec2 point_velocity{velocity.x - omega * r.y, velocity.y + omega * r.x};
      // The impulse that stops the point is -K^{-1} v.
      const EffectiveMass& m = masses[i];
      const Vec2 stop{-(m.k22 * point_velocity.x - m.k12 * point_velocity.y) / m.determinant,
                      -(-m.k12 * point_velocity.x + m.k11 * point_velocity.y) / m.determinant};
      Vec2 accumulated = impulses_[i] + stop;
      const double magnitude = norm(accumulated);
      if (magnitude > capacity) {
        const double slip = norm(point_velocity);
        accumulated = slip > 1e-12 ? (-capacity / slip) * point_velocity : (capacity / magnitude) * accumulated;
      }
      const Vec2 change = accumulated - impulses_[i];
      velocity = velocity + inverse_mass * change;
      omega += inverse_inertia * cross(r, change);
      impulses_[i] = accumulated;
    }
  }
  // Gauss-Seidel over many coupled points converges slowly to a stop, so a body that the budget can hold
  // would creep. Try the exact stop: spread the stopping impulse -M xi over the points in proportion to
  // their load (force) and to load times lever arm (moment); the centroid of the loads is the centre of
  // mass, so the two parts do not mix. If every point stays inside its disc, the body sticks exactly.
  {
    // The whole step's friction impulse that would leave the body at rest, as a body wrench.
    Vec2 stop_linear = (-1.0 / inverse_mass) * velocity;
    double stop_angular = -omega / inverse_inertia;
    double second_moment = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      second_moment += points_[i].load_share * dot(arms[i], arms[i]);
      stop_linear = stop_linear + impulses_[i];
      stop_angular += cross(arms[i], impulses_[i]);
    }
    bool sticks = second_moment > 0.0;
    std::vector<Vec2> held(count);
    for (std::size_t i = 0; i < count && sticks; ++i) {
      const double share = points_[i].load_share;
      const Vec2 perpendicular{-arms[i].y, arms[i].x};
      held[i] = share * stop_linear + (stop_angular * share / second_moment) * perpendicular;
      sticks = norm(held[i]) <= friction_coefficient_ * weight * share * time_step;
    }
    if (sticks) {
      impulses_ = held;
      velocity = {};
      omega = 0.0;
    }
  }
  Twist2 wrench;
  for (std::size_t i = 0; i < count; ++i) {
    wrench.vx += impulses_[i].x / time_step;
    wrench.vy += impulses_[i].y / time_step;
    wrench.omega += cross(arms[i], impulses_[i]) / time_step;
  }
  last_wrench_ = wrench;
  body_->setLinearVelocity(btVector3(velocity.x, velocity.y, 0.0));
  body_->setAngularVelocity(btVector3(0.0, 0.0, omega));
}

double FootprintFriction::planar_heading() const {
  const btMatrix3x3& basis = body_->getWorldTransform().getBasis();
  return std::atan2(basis[1][0], basis[0][0]);
}

}  // namespace iinv::sim
