#pragma once
/// The wheels of a synchro-drive base as one Bullet constraint with three rows, solved together with the
/// contacts: the side row (no side slip), the drive motor along the wheels' heading, and the steering
/// motor that turns the heading (and the bumper, which turns with it).
///
/// A drive that is switched off still has a row, bounded by the rolling resistance: the robot is then
/// back-drivable along its heading, as the Steerer must be. Wheels are under the centre of mass, so the
/// side row acts at the centre.
///
/// Traction (RobotSpec::traction): `ideal` is the paper's point-mass model with ideal wheel kinematics
/// (the side row is unbounded). `coulomb` bounds the wheels' floor force by mu_w m g (static; the kinetic
/// mu_w once sliding): the side and drive forces share that disc (the split comes from the previous
/// step's forces), so a side load beyond it slips sideways and a drive demand beyond it spins the wheels
/// (the robot gets only the sliding force); the yaw torque the floor can hold is the disc times the
/// wheels' distance from the centre. With a cornering stiffness (RobotSpec::cornering_stiffness) the tyres
/// also drift sideways below the grip, at the slip angle their side force needs.
#include <btBulletDynamicsCommon.h>

#include "sim/physics/body_specs.hpp"

namespace iinv::sim {

/// What a robot's controller asked of its two motors for one step: enough to drive the same wheels again
/// without the controller (the simulator's benchmark replays a trial's commands this way).
struct WheelCommand {
  bool drive_on = false;
  double drive_speed = 0.0;
  bool steer_on = true;
  double steer_rate = 0.0;
};

class SynchroDriveConstraint : public btTypedConstraint {
 public:
  SynchroDriveConstraint(btRigidBody& robot_body, const RobotSpec& spec);

  /// Drive at `speed` [m/s] along the heading (negative: backwards), with at most the motor's force.
  void drive(double speed) {
    drive_on_ = true;
    drive_speed_ = speed;
  }
  /// Switch the drive off: the wheels roll freely against the rolling resistance.
  void drive_off() {
    drive_on_ = false;
    drive_speed_ = 0.0;
  }
  /// Turn the heading at `rate` [rad/s] (clamped to the servo's speed), with at most the steering torque.
  void steer(double rate);
  /// Hold the heading with the steering servo (rate 0).
  void hold_heading() { steer(0.0); }
  /// Switch the steering servo off: contact torques turn the heading against the train's friction.
  void steer_off() {
    steer_on_ = false;
    steer_rate_ = 0.0;
  }

  WheelCommand command() const { return {drive_on_, drive_speed_, steer_on_, steer_rate_}; }
  /// Sets both motors as `command` says (a replayed rate is already clamped).
  void apply(const WheelCommand& command) {
    drive_on_ = command.drive_on;
    drive_speed_ = command.drive_speed;
    steer_on_ = command.steer_on;
    steer_rate_ = command.steer_rate;
  }

  bool drive_on() const { return drive_on_; }
  double commanded_speed() const { return drive_speed_; }
  double commanded_steer_rate() const { return steer_rate_; }

  /// The wheels' floor force of the last step [N], along the heading and across it (world frame split).
  double last_drive_force() const { return last_drive_force_; }
  double last_side_force() const { return last_side_force_; }
  /// The floor's traction limit [N] in the last step (infinite under ideal traction).
  double traction_limit() const { return traction_limit_; }
  /// The last step's wheel forces used at least 98 % of the traction disc (the wheels slip or spin).
  bool traction_saturated() const;
  /// The side speed [m/s] the tyres' slip angle gives in this step (0 for rigid tyres): side motion
  /// beyond it is sliding.
  double elastic_side_speed() const { return elastic_side_speed_; }
  /// The tyres' slip angle [rad] for the side force they carry (0 for rigid tyres).
  double slip_angle() const { return slip_angle_; }

  void buildJacobian() override;
  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0.0; }

 private:
  void read_last_forces(double c, double s);
  void update_slip_angle(double along, double step);

  btRigidBody& body_;
  RobotSpec spec_;
  btJointFeedback feedback_;
  bool drive_on_ = false;
  double drive_speed_ = 0.0;
  bool steer_on_ = true;
  double steer_rate_ = 0.0;
  double last_drive_force_ = 0.0, last_side_force_ = 0.0;
  double traction_limit_ = SIMD_INFINITY;
  double filtered_side_force_ = 0.0;  // the side force averaged over the relaxation length [N]
  double elastic_side_speed_ = 0.0, slip_angle_ = 0.0;
};

}  // namespace iinv::sim
