#include "sim/physics/synchro_drive.hpp"

#include <algorithm>
#include <cmath>

namespace iinv::sim {

namespace {

// Wheel or side speed [m/s] beyond which the tyres count as sliding (kinetic friction).
constexpr double sliding_speed = 0.005;

double disc_remainder(double limit, double used) { return std::sqrt(std::max(0.0, limit * limit - used * used)); }

}  // namespace

SynchroDriveConstraint::SynchroDriveConstraint(btRigidBody& robot_body, const RobotSpec& spec)
    : btTypedConstraint(D6_CONSTRAINT_TYPE, robot_body), body_(robot_body), spec_(spec) {
  feedback_.m_appliedForceBodyA.setZero();
  feedback_.m_appliedTorqueBodyA.setZero();
  setJointFeedback(&feedback_);
}

void SynchroDriveConstraint::steer(double rate) {
  steer_on_ = true;
  steer_rate_ = std::clamp(rate, -spec_.max_steer_rate, spec_.max_steer_rate);
}

bool SynchroDriveConstraint::traction_saturated() const {
  return spec_.traction == Traction::coulomb &&
         std::hypot(last_drive_force_, last_side_force_) >= 0.98 * traction_limit_;
}

void SynchroDriveConstraint::read_last_forces(double c, double s) {
  // Bullet's feedback holds the previous solve's force of all rows on the robot; buildJacobian runs
  // before the next solve's setup zeroes it (just before getInfo1).
  const btVector3& force = feedback_.m_appliedForceBodyA;
  last_drive_force_ = force.x() * c + force.y() * s;
  last_side_force_ = -force.x() * s + force.y() * c;
}

void SynchroDriveConstraint::update_slip_angle(double along, double step) {
  if (!(spec_.cornering_stiffness > 0.0)) return;
  // A linear tyre: side force F = C_alpha alpha, with alpha = side speed / |v| (small angles). The force
  // is the solver's, so the drift is set from the last steps' side force, averaged over the relaxation
  // length sigma. That loop is explicit: a change dF of the drift target costs the robot's inertia
  // m |v| / (C_alpha dt) dF in the next step, so the average's weight per step, dt |v| / sigma, must stay
  // below the inverse of that gain (docs/simulator.md); it is capped at half of it.
  const double stiffness = spec_.cornering_stiffness * spec_.mass * standard_gravity;  // C_alpha [N/rad]
  const double speed = std::abs(along);
  const double gain = spec_.mass * speed / (stiffness * step);
  double weight = std::min(1.0, step * speed / spec_.relaxation_length);
  if (gain * weight > 0.5) weight = 0.5 / gain;
  filtered_side_force_ += weight * (last_side_force_ - filtered_side_force_);
  slip_angle_ = filtered_side_force_ / stiffness;
  // The floor's force on the robot opposes its drift: a side force +F comes with a drift toward -F.
  elastic_side_speed_ = -speed * slip_angle_;
}

void SynchroDriveConstraint::buildJacobian() {
  const btMatrix3x3& basis = body_.getWorldTransform().getBasis();
  const double heading = std::atan2(basis[1][0], basis[0][0]);
  read_last_forces(std::cos(heading), std::sin(heading));
}

void SynchroDriveConstraint::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = 3;
  info->nub = 0;
}

void SynchroDriveConstraint::getInfo2(btConstraintInfo2* info) {
  const btMatrix3x3& basis = body_.getWorldTransform().getBasis();
  const double heading = std::atan2(basis[1][0], basis[0][0]);
  const double c = std::cos(heading), s = std::sin(heading);
  const int skip = info->rowskip;
  // Bullet's row bounds are impulses: force limit times the step (1 / fps).
  const double step = 1.0 / info->fps;
  const btVector3& velocity = body_.getLinearVelocity();
  const double along = velocity.x() * c + velocity.y() * s;
  const double across = -velocity.x() * s + velocity.y() * c;

  // The floor's traction disc, shared by the side and drive rows (split as in the last step).
  double side_limit = SIMD_INFINITY, drive_traction = SIMD_INFINITY, yaw_limit = SIMD_INFINITY;
  if (spec_.traction == Traction::coulomb) {
    update_slip_angle(along, step);
    const bool wheels_spin = drive_on_ && std::abs(drive_speed_ - along) > sliding_speed &&
                             std::abs(last_drive_force_) >= 0.98 * traction_limit_;
    const bool sliding = std::abs(across - elastic_side_speed_) > sliding_speed || wheels_spin;
    traction_limit_ =
        spec_.wheel_friction * (sliding ? spec_.wheel_kinetic_ratio : 1.0) * spec_.mass * standard_gravity;
    side_limit = disc_remainder(traction_limit_, last_drive_force_);
    drive_traction = disc_remainder(traction_limit_, last_side_force_);
    yaw_limit = traction_limit_ * spec_.wheel_base_radius;
  } else {
    traction_limit_ = SIMD_INFINITY;
  }

  // Row 0: the side row, target lateral velocity the tyres' slip-angle drift (zero for rigid tyres), bounded
  // by the traction left by the drive.
  info->m_J1linearAxis[0] = -s;
  info->m_J1linearAxis[1] = c;
  info->m_constraintError[0] = elastic_side_speed_;
  info->m_lowerLimit[0] = side_limit == SIMD_INFINITY ? -SIMD_INFINITY : -side_limit * step;
  info->m_upperLimit[0] = side_limit == SIMD_INFINITY ? SIMD_INFINITY : side_limit * step;

  // Row 1: the drive motor, a velocity servo whose force falls linearly with speed in the commanded
  // direction (a DC motor's line; it brakes with the full stall force), or the rolling resistance when
  // off (back-drivable). Either way at most the traction left by the side force.
  info->m_J1linearAxis[skip + 0] = c;
  info->m_J1linearAxis[skip + 1] = s;
  info->m_constraintError[skip] = drive_on_ ? drive_speed_ : 0.0;
  double forward = spec_.rolling_resistance, backward = spec_.rolling_resistance;
  if (drive_on_) {
    // Along the motion the force falls with speed; against it (braking, starting) the stall force.
    const double stall = spec_.drive_force_limit;
    const double motoring = stall * std::clamp(1.0 - std::abs(along) / spec_.drive_free_speed, 0.0, 1.0);
    forward = along > 0.0 ? motoring : stall;
    backward = along < 0.0 ? motoring : stall;
  }
  info->m_lowerLimit[skip] = -std::min(backward, drive_traction) * step;
  info->m_upperLimit[skip] = std::min(forward, drive_traction) * step;

  // Row 2: the steering motor, a rate servo bounded by its torque, or the train's friction when off; the
  // floor holds at most the yaw torque of the traction disc at the wheels.
  info->m_J1angularAxis[2 * skip + 2] = 1.0;
  info->m_constraintError[2 * skip] = steer_on_ ? steer_rate_ : 0.0;
  const double steer_torque = std::min(steer_on_ ? spec_.steer_torque_limit : spec_.steer_free_torque, yaw_limit);
  info->m_lowerLimit[2 * skip] = -steer_torque * step;
  info->m_upperLimit[2 * skip] = steer_torque * step;
}

}  // namespace iinv::sim
