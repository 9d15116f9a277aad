#pragma once
/// A velocity-controlled point pusher fixed in a body's frame: the velocity of body point `local_point`
/// along the body-fixed direction `local_direction` is held at `speed`, by a force along that direction
/// only. It is the idealised frictionless point push of the quasi-static pushing literature (used by the
/// validation tests, where the expected motion follows from the limit surface alone).
#include <btBulletDynamicsCommon.h>

#include "sim/physics/planar_geometry.hpp"

namespace iinv::sim {

class PointPushConstraint : public btTypedConstraint {
 public:
  PointPushConstraint(btRigidBody& body, Vec2 local_point, Vec2 local_direction, double speed);

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0.0; }

 private:
  btRigidBody& body_;
  Vec2 local_point_;
  Vec2 local_direction_;
  double speed_;
};

}  // namespace iinv::sim
