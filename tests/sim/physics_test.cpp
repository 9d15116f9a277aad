// Physics validation against analytic cases (docs/simulator.md, "Validation").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "limit_surface.hpp"
#include "sim/physics/planar_world.hpp"
#include "sim/physics/point_push.hpp"
#include "sim/physics/state_hash.hpp"

namespace iinv::sim {
namespace {

BoxSpec test_box() {
  BoxSpec box;
  box.width = 0.51;
  box.length = 0.58;
  box.mass = 3.0;
  box.floor_friction = 0.35;
  return box;
}

// A box released at v0 decelerates at mu g (Coulomb friction, uniform load, pure translation), so it slides
// v0^2 / (2 mu g) and never turns. Semi-implicit Euler with step dt is within v0 dt of that distance.
TEST(FloorFriction, ReleasedBoxStopsWithinCoulombDistance) {
  PlanarWorld world(0.002);
  const BoxSpec box = test_box();
  const ObjectId id = world.add_box(box, {0, 0, 0.3});
  const double v0 = 0.5;
  world.object_body(id).setLinearVelocity(btVector3(v0 * std::cos(1.0), v0 * std::sin(1.0), 0));
  for (int i = 0; i < 1000; ++i) world.step();
  const Pose2 pose = world.object_pose(id);
  const double expected = v0 * v0 / (2.0 * box.floor_friction * standard_gravity);  // 0.03641 m
  EXPECT_NEAR(std::hypot(pose.x, pose.y), expected, v0 * world.time_step());
  EXPECT_NEAR(std::atan2(pose.y, pose.x), 1.0, 1e-9);  // slid straight along its initial velocity
  EXPECT_NEAR(pose.theta, 0.3, 1e-9);                  // and did not turn
  const Twist2 twist = world.object_twist(id);
  EXPECT_NEAR(std::hypot(twist.vx, twist.vy), 0.0, 1e-12);  // at rest: static friction holds it
  EXPECT_NEAR(twist.omega, 0.0, 1e-12);
}

// A load inside the limit surface does not move the box at all: a constant force of 0.9 mu m g stays
// static; 1.1 mu m g accelerates it at (1.1 - 1) mu g (Newton with Coulomb friction mu m g).
TEST(FloorFriction, StaticBelowAndSlidingAboveCoulombLimit) {
  const BoxSpec box = test_box();
  const double limit = box.floor_friction * box.mass * standard_gravity;
  for (double fraction : {0.9, 1.1}) {
    PlanarWorld world(0.002);
    const ObjectId id = world.add_box(box, {0, 0, 0});
    for (int i = 0; i < 500; ++i) {
      world.object_body(id).applyCentralForce(btVector3(fraction * limit, 0, 0));
      world.step();
    }
    const double expected_speed = std::max(0.0, (fraction - 1.0) * box.floor_friction * standard_gravity) * 1.0;
    // Tolerance: 1e-5 m/s, well below one step's velocity change 0.1 mu g dt = 6.9e-4 m/s (the first step
    // from rest is where the solver's split between sticking and sliding is decided).
    EXPECT_NEAR(world.object_twist(id).vx, expected_speed, 1e-5) << fraction;
    if (fraction < 1.0) {
      EXPECT_NEAR(world.object_pose(id).x, 0.0, 1e-12);
    }
  }
}

// A push through the centre of friction (the centroid, for uniform pressure) has no moment about it, so by
// symmetry the box translates along the push and does not turn.
TEST(FloorFriction, PushThroughCentreOfFrictionTranslates) {
  PlanarWorld world(0.002);
  const BoxSpec box = test_box();
  const ObjectId id = world.add_box(box, {0, 0, 0});
  PointPushConstraint push(world.object_body(id), {0, -box.length / 2}, {0, 1}, 0.2);
  world.bullet().addConstraint(&push);
  for (int i = 0; i < 1000; ++i) world.step();
  world.bullet().removeConstraint(&push);
  const Pose2 pose = world.object_pose(id);
  EXPECT_NEAR(pose.y, 0.2 * 2.0, 0.005);
  EXPECT_NEAR(pose.x, 0.0, 1e-9);
  EXPECT_NEAR(pose.theta, 0.0, 1e-9);
}

// The same with a robot: a driven synchro-drive base whose bumper meets the middle of the rear face
// carries the box 0.8 m without turning it (symmetry again; the bound allows Bullet's contact noise).
TEST(FloorFriction, RobotPushThroughCentreTranslates) {
  PlanarWorld world(0.002);
  const BoxSpec box = test_box();
  const ObjectId id = world.add_box(box, {0, 0, 0});
  RobotSpec robot;
  const RobotId pusher = world.add_robot(robot, {0, -box.length / 2 - robot.radius - 0.01, std::numbers::pi / 2});
  world.wheels(pusher).drive(0.2);
  world.wheels(pusher).hold_heading();
  for (int i = 0; i < 2500; ++i) world.step();
  const Pose2 pose = world.object_pose(id);
  EXPECT_GT(pose.y, 0.8);
  EXPECT_NEAR(pose.x, 0.0, 1e-3);
  EXPECT_NEAR(pose.theta, 0.0, radians(0.5));
}

// The round base meets a flat face at one point: the tangent point of a circle of radius r on a line, at
// the robot's heading from its centre, r = 0.15 m in front of it, at the shared mid-height z = 0.15 m (both
// bodies stand on the floor with height 0.30 m), and the manifold holds that one point.
TEST(Contacts, RoundRobotTouchesFaceAtOnePointAtMidHeight) {
  PlanarWorld world(0.002);
  const BoxSpec box = test_box();
  world.add_box(box, {0, 0, 0});
  RobotSpec robot;
  const RobotId pusher = world.add_robot(robot, {0, -box.length / 2 - robot.radius - 0.01, std::numbers::pi / 2});
  world.wheels(pusher).drive(0.2);
  world.wheels(pusher).hold_heading();
  for (int i = 0; i < 500; ++i) world.step();
  const btDispatcher& dispatcher = *world.bullet().getDispatcher();
  ASSERT_EQ(dispatcher.getNumManifolds(), 1);
  const btPersistentManifold* manifold = const_cast<btDispatcher&>(dispatcher).getManifoldByIndexInternal(0);
  ASSERT_EQ(manifold->getNumContacts(), 1);
  const btManifoldPoint& point = manifold->getContactPoint(0);
  const Pose2 pose = world.robot_pose(pusher);
  const btVector3 on_robot =
      manifold->getBody0() == &world.robot_body(pusher) ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
  EXPECT_NEAR(on_robot.x(), pose.x + robot.radius * std::cos(pose.theta), 2e-3);
  EXPECT_NEAR(on_robot.y(), pose.y + robot.radius * std::sin(pose.theta), 2e-3);
  EXPECT_NEAR(on_robot.z(), robot.height / 2.0, 1e-9);
}

// An offset push: a frictionless point pusher at (d, -l/2) moving along +y at speed v. Quasi-statically the
// box rotates counter-clockwise (the push's moment d F > 0) about the centre of rotation (-c, 0) at which the
// limit surface's wrench has moment arm d; the pusher's point then moves at omega (d + c) along y, so
// omega = v / (d + c). c is found by bisection on the fine-grid integral (limit_surface.hpp).
TEST(FloorFriction, OffsetPushTurnsAsLimitSurfacePredicts) {
  const BoxSpec box = test_box();
  const double d = 0.10, v = 0.1;
  const double expected_omega = v * test_support::heading_rate_of_offset_push(box.width, box.length, d);
  const double c = 1.0 / test_support::heading_rate_of_offset_push(box.width, box.length, d) - d;

  PlanarWorld world(0.002);
  const ObjectId id = world.add_box(box, {0, 0, 0});
  PointPushConstraint push(world.object_body(id), {d, -box.length / 2}, {0, 1}, v);
  world.bullet().addConstraint(&push);
  for (int i = 0; i < 500; ++i) world.step();  // 1 s of transient
  const double theta_start = world.object_pose(id).theta;
  for (int i = 0; i < 500; ++i) world.step();
  const double omega = (world.object_pose(id).theta - theta_start) / 1.0;
  world.bullet().removeConstraint(&push);
  RecordProperty("centre_of_rotation_c", std::to_string(c));
  RecordProperty("omega_expected", std::to_string(expected_omega));
  RecordProperty("omega_simulated", std::to_string(omega));
  EXPECT_GT(omega, 0.0);  // counter-clockwise
  // 8 x 8 sample points against the continuum: the discretised limit surface differs by a few per cent.
  EXPECT_NEAR(omega, expected_omega, 0.05 * expected_omega);
}

// The drive stalls when the box needs more than its force: 4 kg at mu 0.8 needs 31.4 N > 25 N; at mu 0.5
// it needs 19.6 N < 25 N and moves (Coulomb: F = mu m g against the motor limit).
TEST(SynchroDrive, DriveStallsBeyondItsForceLimit) {
  for (double mu : {0.8, 0.5}) {
    PlanarWorld world(0.002);
    BoxSpec box = test_box();
    box.mass = 4.0;
    box.floor_friction = mu;
    const ObjectId id = world.add_box(box, {0, 0, 0});
    RobotSpec robot;
    const RobotId pusher = world.add_robot(robot, {0, -box.length / 2 - robot.radius - 0.005, std::numbers::pi / 2});
    world.wheels(pusher).drive(0.2);
    for (int i = 0; i < 250; ++i) world.step();  // the impact itself may slide the box a little
    const double y_after_impact = world.object_pose(id).y;
    for (int i = 0; i < 750; ++i) world.step();
    if (mu * box.mass * standard_gravity > robot.drive_force_limit) {
      EXPECT_NEAR(world.object_pose(id).y, y_after_impact, 1e-6) << mu;  // stalled
      EXPECT_NEAR(world.robot_wheel_speed(pusher), 0.0, 1e-6);
    } else {
      EXPECT_GT(world.object_pose(id).y, 0.3) << mu;
    }
  }
}

// An undriven base is back-drivable along its heading: a 2 N push along it accelerates it at
// (2 - 0.5 rolling resistance) / 2 kg = 0.75 m/s^2; a 20 N push across it does nothing (no side slip).
TEST(SynchroDrive, BackDrivableAlongHeadingRigidAcross) {
  PlanarWorld world(0.002);
  RobotSpec robot;
  const RobotId id = world.add_robot(robot, {0, 0, 0.5});
  world.wheels(id).drive_off();
  world.wheels(id).hold_heading();
  for (int i = 0; i < 500; ++i) {
    world.robot_body(id).applyCentralForce(btVector3(2.0 * std::cos(0.5), 2.0 * std::sin(0.5), 0) +
                                           btVector3(-20.0 * std::sin(0.5), 20.0 * std::cos(0.5), 0));
    world.step();
  }
  EXPECT_NEAR(world.robot_wheel_speed(id), 0.75, 1e-6);
  const Twist2 twist =
      world.robot_body(id).getLinearVelocity().length() > 0 ? planar_twist(world.robot_body(id)) : Twist2{};
  EXPECT_NEAR(-twist.vx * std::sin(0.5) + twist.vy * std::cos(0.5), 0.0, 1e-9);
  EXPECT_NEAR(world.robot_pose(id).theta, 0.5, 1e-9);
}

// The steering servo turns the heading at the commanded rate: 1 rad/s for 1 s is 1 rad, less the spin-up:
// the servo accelerates at T / I = 5 / (2 * 0.15^2 / 2) = 222 rad/s^2, losing at most w^2 I / (2 T) = 2.25 mrad.
TEST(SynchroDrive, SteeringTurnsHeadingAtCommandedRate) {
  PlanarWorld world(0.002);
  const RobotSpec robot;
  const RobotId id = world.add_robot(robot, {0, 0, 0});
  world.wheels(id).steer(1.0);
  for (int i = 0; i < 500; ++i) world.step();
  const double inertia = robot.mass * robot.radius * robot.radius / 2.0;
  const double spin_up_loss = inertia / (2.0 * robot.steer_torque_limit);
  EXPECT_LE(world.robot_pose(id).theta, 1.0 + 1e-9);
  EXPECT_GE(world.robot_pose(id).theta, 1.0 - spin_up_loss - 1e-9);
}

std::uint64_t scripted_scene_hash(double offset) {
  PlanarWorld world(0.002);
  const BoxSpec box = test_box();
  world.add_box(box, {0, 0, 0});
  world.add_wall({-2, 1}, {2, 1});
  RobotSpec robot;
  const RobotId pusher = world.add_robot(robot, {offset, -box.length / 2 - robot.radius - 0.01, std::numbers::pi / 2});
  world.wheels(pusher).drive(0.25);
  for (int i = 0; i < 1500; ++i) {
    world.wheels(pusher).steer(i < 700 ? 0.2 : -0.2);
    world.step();
  }
  return hash_world_state(world);
}

// A fresh world repeats bit for bit; a different start gives a different state.
TEST(Determinism, FreshWorldRepeatsBitForBit) {
  EXPECT_EQ(scripted_scene_hash(0.05), scripted_scene_hash(0.05));
  EXPECT_NE(scripted_scene_hash(0.05), scripted_scene_hash(0.06));
}

}  // namespace
}  // namespace iinv::sim
