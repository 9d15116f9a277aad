// Sensors: the bumper's 15 contact modes, sonar ranges, noiseless odometry.
#include <gtest/gtest.h>

#include <numbers>

#include "sim/sensors/bumper.hpp"
#include "sim/sensors/odometry.hpp"
#include "sim/sensors/sonar.hpp"

namespace iinv::sim {
namespace {

// By construction (bumper.hpp): mode m is centred on -90 + 11.25 m degrees; odd = one button, even = two.
TEST(Bumper, ModeCentresMapToTheirModes) {
  for (int mode = 1; mode <= bumper_mode_count; ++mode) {
    const std::uint8_t buttons = bumper_buttons_for_angle(bumper_mode_angle(mode));
    EXPECT_EQ(bumper_mode_for_buttons(buttons), mode);
    EXPECT_EQ(std::popcount(static_cast<unsigned>(buttons)), mode % 2 == 1 ? 1 : 2) << mode;
  }
  EXPECT_EQ(bumper_mode_for_buttons(bumper_buttons_for_angle(0.0)), 8);  // straight ahead
  EXPECT_EQ(bumper_buttons_for_angle(radians(120.0)), 0);                // behind the bumper
}

// A pair zone is 7.5 deg wide: 3.7 deg from the boundary between buttons 4 and 5 (0 deg) is still even,
// 3.8 deg is button 4 or 5 alone.
TEST(Bumper, PairZonesAreSevenAndAHalfDegrees) {
  const double boundary = radians(-90.0 + 4 * 22.5);
  EXPECT_EQ(bumper_mode_for_buttons(bumper_buttons_for_angle(boundary + radians(3.7))), 8);
  EXPECT_EQ(bumper_mode_for_buttons(bumper_buttons_for_angle(boundary + radians(3.8))), 9);
  EXPECT_EQ(bumper_mode_for_buttons(bumper_buttons_for_angle(boundary - radians(3.8))), 7);
}

// A robot driven head-on into a box face touches it straight ahead: mode 8.
TEST(Bumper, HeadOnContactIsModeEight) {
  PlanarWorld world(0.002);
  BoxSpec box;
  world.add_box(box, {0, 0, 0});
  const RobotId robot = world.add_robot(RobotSpec{}, {0, -box.length / 2 - 0.16, std::numbers::pi / 2});
  world.wheels(robot).drive(0.1);
  for (int i = 0; i < 200; ++i) world.step();
  const BumperReading reading = read_bumper(world, robot);
  EXPECT_EQ(reading.mode, 8);
  EXPECT_TRUE(reading.touching_object);
}

// A wall 1.0 m beyond the robot's rim straight ahead: the sonar reads 1.0 m within 4 sigma (+ the 5 mm
// start offset of the ray and half the wall's 5 cm thickness, which the ray meets first).
TEST(Sonar, RangeToWallWithinNoise) {
  PlanarWorld world(0.002);
  const RobotSpec robot_spec;
  const RobotId robot = world.add_robot(robot_spec, {0, 0, 0});
  const double wall_face = robot_spec.radius + 1.0;
  world.add_wall({wall_face + 0.025, -1}, {wall_face + 0.025, 1}, 0.05);
  world.step();
  Random random(7);
  SonarSpec spec;
  const double range = sonar_range(world, robot, 0.0, spec, random);
  EXPECT_NEAR(range, 1.0 - 0.005, 4 * spec.noise_sigma);
  EXPECT_EQ(sonar_range(world, robot, std::numbers::pi, spec, random), spec.max_range);  // nothing behind
}

// Without noise, dead reckoning of no-side-slip wheels reproduces the true pose (up to the one-step
// discretisation of a 0.2 m/s, 0.5 rad/s arc: about v w dt^2 per step).
TEST(Odometry, NoiselessDeadReckoningFollowsTruePose) {
  PlanarWorld world(0.002);
  const RobotId robot = world.add_robot(RobotSpec{}, {0.5, 0.2, 0.3});
  Odometry odometry(world, robot, world.robot_pose(robot), {0.0, 0.0});
  Random random(1);
  for (int i = 0; i < 1000; ++i) {
    world.wheels(robot).drive(0.2);
    world.wheels(robot).steer(0.5);
    world.step();
    odometry.update(world, random);
  }
  const Pose2 truth = world.robot_pose(robot), estimate = odometry.estimate();
  EXPECT_NEAR(estimate.x, truth.x, 2e-3);
  EXPECT_NEAR(estimate.y, truth.y, 2e-3);
  EXPECT_NEAR(estimate.theta, truth.theta, 1e-9);
}

}  // namespace
}  // namespace iinv::sim
