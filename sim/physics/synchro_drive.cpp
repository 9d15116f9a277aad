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
    const bool wheels_spin = drive_on_ && std::abs(drive_speed_ - along) > sliding_speed &&
                             std::abs(last_drive_force_) >= 0.98 * traction_limit_;
    const bool sliding = std::abs(across) > sliding_speed || wheels_spin;
    traction_limit_ =
        spec_.wheel_friction * (sliding ? spec_.wheel_kinetic_ratio : 1.0) * spec_.mass * standard_gravity;
    side_limit = disc_remainder(traction_limit_, last_drive_force_);
    drive_traction = disc_remainder(traction_limit_, last_side_force_);
    yaw_limit = traction_limit_ * spec_.wheel_base_radius;
  } else {
    traction_limit_ = SIMD_INFINITY;
  }

  // Row 0: the side row, target lateral velocity zero, bounded by the traction left by the drive.
  info->m_J1linearAxis[0] = -s;
  info->m_J1linearAxis[1] = c;
  info->m_constraintError[0] = 0.0;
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
