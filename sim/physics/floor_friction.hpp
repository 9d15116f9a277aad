#pragma once
/// Quasi-static floor friction of a sliding object: Coulomb friction at sample points over its footprint,
/// each carrying a known share of the weight (the limit-surface model of Goyal, Ruina and Papadopoulos).
///
/// Bullet is given no floor at all (its floor contact puts a box's weight on an arbitrary corner, see
/// docs/simulator.md); this class replaces it. After Bullet's contact solve and before positions are
/// integrated, it solves the friction impulses of the step by projected Gauss-Seidel over the sample
/// points, each clamped to its own isotropic Coulomb disc of radius mu * N_i * dt. So the resulting wrench
/// always lies in the limit surface, a body whose load lies inside it stays at rest exactly (no creep), and
/// a sliding body feels the wrench the limit surface assigns to its twist.
///
/// One step's friction budget is spent in two phases that share their accumulated impulses: `begin_step`
/// before Bullet's solve acts on the velocity carried over (so a sliding body reaches the solver already
/// slowed and the contacts and pushers it meets are satisfied when positions are integrated), and
/// `finish_step` after it stops what the solve set moving if the budget suffices (so a push below the
/// limit surface never creeps). A saturated point's impulse is opposite its slip velocity (maximal
/// dissipation), not the radial projection of the stopping impulse, which would weaken sliding friction.
#include <vector>

#include "sim/physics/planar_geometry.hpp"

class btRigidBody;

namespace iinv::sim {

/// A sample point of the footprint in the body frame and its share of the normal load (shares sum to 1).
struct PressurePoint {
  Vec2 local;
  double load_share = 0.0;
};

/// A uniform pressure over a w x l rectangle: an nx x ny grid of cell centres with equal shares.
std::vector<PressurePoint> uniform_rectangle_pressure(double width, double length, int samples_x, int samples_y);

/// The floor friction of one rigid body.
class FootprintFriction {
 public:
  FootprintFriction(btRigidBody* body, double friction_coefficient, double gravity, std::vector<PressurePoint> points,
                    int iterations = 8);

  /// Phase 1, before the contact solve: starts this step's impulses from zero and applies them.
  void begin_step(double time_step);
  /// Phase 2, between the contact solve and integration: continues with the same impulse budget.
  void finish_step(double time_step);

  /// The friction wrench of the last step [N, N, N m], from the accumulated impulses.
  Twist2 last_wrench() const { return last_wrench_; }
  double friction_coefficient() const { return friction_coefficient_; }
  void set_friction_coefficient(double mu) { friction_coefficient_ = mu; }

 private:
  btRigidBody* body_;
  double friction_coefficient_;
  double gravity_;
  std::vector<PressurePoint> points_;
  int iterations_;
  void iterate(double time_step);
  double planar_heading() const;
  std::vector<Vec2> impulses_;  // this step's accumulated impulse per point, world frame
  Twist2 last_wrench_;
};

}  // namespace iinv::sim
