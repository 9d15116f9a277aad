#include "sim/physics/synchro_drive.hpp"

#include <algorithm>
#include <cmath>

namespace iinv::sim {

SynchroDriveConstraint::SynchroDriveConstraint(btRigidBody& robot_body, const RobotSpec& spec)
    : btTypedConstraint(D6_CONSTRAINT_TYPE, robot_body), body_(robot_body), spec_(spec) {}

void SynchroDriveConstraint::steer(double rate) {
  steer_on_ = true;
  steer_rate_ = std::clamp(rate, -spec_.max_steer_rate, spec_.max_steer_rate);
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

  // Row 0: no side slip. Unbounded, target lateral velocity zero.
  info->m_J1linearAxis[0] = -s;
  info->m_J1linearAxis[1] = c;
  info->m_constraintError[0] = 0.0;
  info->m_lowerLimit[0] = -SIMD_INFINITY;
  info->m_upperLimit[0] = SIMD_INFINITY;

  // Row 1: the drive motor, a velocity servo bounded by its force (it stalls beyond it), or the rolling
  // resistance when off (back-drivable).
  info->m_J1linearAxis[skip + 0] = c;
  info->m_J1linearAxis[skip + 1] = s;
  info->m_constraintError[skip] = drive_on_ ? drive_speed_ : 0.0;
  const double drive_impulse = (drive_on_ ? spec_.drive_force_limit : spec_.rolling_resistance) * step;
  info->m_lowerLimit[skip] = -drive_impulse;
  info->m_upperLimit[skip] = drive_impulse;

  // Row 2: the steering motor, a rate servo bounded by its torque, or the train's friction when off.
  info->m_J1angularAxis[2 * skip + 2] = 1.0;
  info->m_constraintError[2 * skip] = steer_on_ ? steer_rate_ : 0.0;
  const double steer_impulse = (steer_on_ ? spec_.steer_torque_limit : spec_.steer_free_torque) * step;
  info->m_lowerLimit[2 * skip] = -steer_impulse;
  info->m_upperLimit[2 * skip] = steer_impulse;
}

}  // namespace iinv::sim
