// Coulomb wheel traction and the DC drive line (docs/simulator.md, "Wheel traction"): each expected value
// from Coulomb's law or the motor's line by hand, for a 2 kg robot with tyre mu 0.6 (kinetic 0.8 x 0.6):
// grip mu m g = 0.6 * 2 * 9.81 = 11.772 N static, 9.418 N sliding.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/physics/planar_world.hpp"

namespace iinv::sim {
namespace {

RobotSpec coulomb_robot() {
  RobotSpec robot;
  robot.traction = Traction::coulomb;
  return robot;
}

double side_speed(const PlanarWorld& world, RobotId id) {
  const Pose2 pose = world.robot_pose(id);
  const Twist2 twist = planar_twist(world.robot_body(id));
  return -twist.vx * std::sin(pose.theta) + twist.vy * std::cos(pose.theta);
}

// A side push of 0.9 x grip (10.59 N) is held; 1.2 x grip (14.13 N) slides the robot sideways at
// (14.13 - 9.418) / 2 = 2.354 m/s^2, so 1 s of it ends at 2.354 m/s (within the first steps' static grip:
// 2 ms at (14.13 - 11.77) / 2 differs by < 0.01 m/s).
TEST(Traction, SideSlipBeyondCoulombGrip) {
  for (const double factor : {0.9, 1.2}) {
    PlanarWorld world(0.002);
    const RobotSpec robot = coulomb_robot();
    const RobotId id = world.add_robot(robot, {0, 0, 0});
    world.wheels(id).drive_off();
    world.wheels(id).hold_heading();
    const double grip = robot.wheel_friction * robot.mass * standard_gravity;
    for (int i = 0; i < 500; ++i) {
      world.robot_body(id).applyCentralForce(btVector3(0, factor * grip, 0));
      world.step();
    }
    const double expected = factor < 1.0 ? 0.0 : (factor * grip - robot.wheel_kinetic_ratio * grip) / robot.mass;
    EXPECT_NEAR(side_speed(world, id), expected, factor < 1.0 ? 1e-6 : 0.01) << factor;
  }
}

// The ideal model holds any side push (the paper's wheels): 5 x grip, no side motion.
TEST(Traction, IdealWheelsNeverSlip) {
  PlanarWorld world(0.002);
  RobotSpec robot;
  const RobotId id = world.add_robot(robot, {0, 0, 0});
  world.wheels(id).drive_off();
  for (int i = 0; i < 200; ++i) {
    world.robot_body(id).applyCentralForce(btVector3(0, 58.9, 0));
    world.step();
  }
  EXPECT_NEAR(side_speed(world, id), 0.0, 1e-9);
}

// A drive against an immovable block: the motor's 25 N stall force exceeds the 11.77 N grip, so the wheels
// spin and the floor gives the sliding grip 9.418 N; under ideal traction the full 25 N stall force.
TEST(Traction, SpinOutGivesOnlyTheSlidingGrip) {
  for (const Traction traction : {Traction::coulomb, Traction::ideal}) {
    PlanarWorld world(0.002);
    BoxSpec block;
    block.mass = 10.0;
    block.floor_friction = 1.5;  // needs 147 N to move
    world.add_box(block, {0, 0, 0});
    RobotSpec robot;
    robot.traction = traction;
    const RobotId id = world.add_robot(robot, {-block.width / 2 - robot.radius - 0.002, 0, 0});
    world.wheels(id).drive(0.2);
    world.wheels(id).hold_heading();
    for (int i = 0; i < 500; ++i) world.step();
    const double expected = traction == Traction::coulomb
                                ? robot.wheel_kinetic_ratio * robot.wheel_friction * robot.mass * standard_gravity
                                : robot.drive_force_limit;
    EXPECT_NEAR(world.wheels(id).last_drive_force(), expected, 0.02 * expected);
    EXPECT_NEAR(world.robot_wheel_speed(id), 0.0, 1e-3);
  }
}

// The DC line: stall force 25 N falling to 0 at 0.6 m/s. A 12.5 N load along the heading, commanded
// 0.5 m/s: the motor balances it at v = 0.6 (1 - 12.5 / 25) = 0.3 m/s (short of the command: loaded, it
// slows); with no load it reaches the command 0.5 m/s.
TEST(Traction, LoadedDriveSlowsOnItsLine) {
  for (const double load : {12.5, 0.0}) {
    PlanarWorld world(0.002);
    RobotSpec robot;
    robot.mass = 10.0;  // grip 58.9 N: the motor, not the tyres, limits
    robot.traction = Traction::coulomb;
    robot.drive_free_speed = 0.6;
    const RobotId id = world.add_robot(robot, {0, 0, 0});
    world.wheels(id).drive(0.5);
    world.wheels(id).hold_heading();
    for (int i = 0; i < 2000; ++i) {
      world.robot_body(id).applyCentralForce(btVector3(-load, 0, 0));
      world.step();
    }
    EXPECT_NEAR(world.robot_wheel_speed(id), load > 0 ? 0.3 : 0.5, 0.005) << load;
  }
}

// The floor holds the steering's yaw torque only up to grip x wheel base = 11.77 N x 0.1 m = 1.18 N m: an
// outside torque of 1.0 N m is held, 1.5 N m turns the robot (the steering's own 5 N m cannot help).
TEST(Traction, YawGripBoundsTheSteeringHold) {
  for (const double torque : {1.0, 1.5}) {
    PlanarWorld world(0.002);
    const RobotSpec robot = coulomb_robot();
    const RobotId id = world.add_robot(robot, {0, 0, 0});
    world.wheels(id).drive_off();
    world.wheels(id).hold_heading();
    for (int i = 0; i < 250; ++i) {
      world.robot_body(id).applyTorque(btVector3(0, 0, torque));
      world.step();
    }
    if (torque < 1.18) EXPECT_NEAR(world.robot_pose(id).theta, 0.0, 1e-6);
    else EXPECT_GT(world.robot_pose(id).theta, 0.1);
  }
}

// Cornering stiffness: a linear tyre carries a side force F at slip angle F / C_alpha, C_alpha = c m g. A
// 2 kg robot with c = 5 /rad (C_alpha = 98.1 N/rad) driving at 0.2 m/s under a side push of half its
// grip, F = 5.886 N, drifts at slip angle 5.886 / 98.1 = 0.06 rad, i.e. 0.2 * 0.06 = 0.012 m/s sideways,
// toward the push. After 2 s (0.4 m, 13 relaxation lengths of 3 cm) the lag has died out: e^-13. At
// rest the same tyres hold the push (no rolling, no slip angle); with rigid tyres (c = 0) it never drifts.
TEST(Traction, CorneringStiffnessDriftsAtTheSlipAngleOfTheSideForce) {
  for (const double stiffness : {5.0, 0.0})
    for (const double speed : {0.2, 0.0}) {
      PlanarWorld world(0.002);
      RobotSpec robot = coulomb_robot();
      robot.cornering_stiffness = stiffness;
      const RobotId id = world.add_robot(robot, {0, 0, 0});
      world.wheels(id).drive(speed);
      world.wheels(id).hold_heading();
      const double push = 0.5 * robot.wheel_friction * robot.mass * standard_gravity;
      for (int i = 0; i < 1000; ++i) {
        world.robot_body(id).applyCentralForce(btVector3(0, push, 0));
        world.step();
      }
      const double expected = stiffness > 0.0 ? speed * 0.06 : 0.0;
      EXPECT_NEAR(side_speed(world, id), expected, 1e-4) << stiffness << " " << speed;
      if (stiffness > 0.0 && speed > 0.0) {
        EXPECT_NEAR(world.wheels(id).slip_angle(), -0.06, 1e-3);
      }
    }
}

}  // namespace
}  // namespace iinv::sim
