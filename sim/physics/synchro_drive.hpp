#pragma once
/// The wheels of a synchro-drive base as one Bullet constraint with three rows, solved together with the
/// contacts: no side slip (an unbounded lateral row), the torque-limited drive motor along the wheels'
/// heading, and the steering motor that turns the heading (and the bumper, which turns with it).
///
/// A drive that is switched off still has a row, bounded by the rolling resistance: the robot is then
/// back-drivable along its heading, as the Steerer must be. Wheels are under the centre of mass, so the
/// lateral row acts at the centre (the paper's point-mass model with ideal wheel kinematics).
#include <btBulletDynamicsCommon.h>

#include "sim/physics/body_specs.hpp"

namespace iinv::sim {

class SynchroDriveConstraint : public btTypedConstraint {
 public:
  SynchroDriveConstraint(btRigidBody& robot_body, const RobotSpec& spec);

  /// Drive at `speed` [m/s] along the heading (negative: backwards), with at most the motor's force.
  void drive(double speed) { drive_on_ = true; drive_speed_ = speed; }
  /// Switch the drive off: the wheels roll freely against the rolling resistance.
  void drive_off() { drive_on_ = false; drive_speed_ = 0.0; }
  /// Turn the heading at `rate` [rad/s] (clamped to the servo's speed), with at most the steering torque.
  void steer(double rate);
  /// Hold the heading with the steering servo (rate 0).
  void hold_heading() { steer(0.0); }
  /// Switch the steering servo off: contact torques turn the heading against the train's friction.
  void steer_off() { steer_on_ = false; steer_rate_ = 0.0; }

  bool drive_on() const { return drive_on_; }
  double commanded_speed() const { return drive_speed_; }
  double commanded_steer_rate() const { return steer_rate_; }

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0.0; }

 private:
  btRigidBody& body_;
  RobotSpec spec_;
  bool drive_on_ = false;
  double drive_speed_ = 0.0;
  bool steer_on_ = true;
  double steer_rate_ = 0.0;
};

}  // namespace iinv::sim
