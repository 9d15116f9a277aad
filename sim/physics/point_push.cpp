#include "sim/physics/point_push.hpp"

#include <cmath>

#include "sim/physics/planar_world.hpp"

namespace iinv::sim {

PointPushConstraint::PointPushConstraint(btRigidBody& body, Vec2 local_point, Vec2 local_direction, double speed)
    : btTypedConstraint(D6_CONSTRAINT_TYPE, body),
      body_(body),
      local_point_(local_point),
      local_direction_((1.0 / norm(local_direction)) * local_direction),
      speed_(speed) {}

void PointPushConstraint::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = 1;
  info->nub = 0;
}

void PointPushConstraint::getInfo2(btConstraintInfo2* info) {
  const Pose2 pose = planar_pose(body_);
  const Vec2 arm = rotate(local_point_, pose.theta);
  const Vec2 direction = rotate(local_direction_, pose.theta);
  // v_point . n = v . n + omega (r x n)_z
  info->m_J1linearAxis[0] = direction.x;
  info->m_J1linearAxis[1] = direction.y;
  info->m_J1angularAxis[2] = cross(arm, direction);
  info->m_constraintError[0] = speed_;
  info->m_lowerLimit[0] = -SIMD_INFINITY;
  info->m_upperLimit[0] = SIMD_INFINITY;
}

}  // namespace iinv::sim
