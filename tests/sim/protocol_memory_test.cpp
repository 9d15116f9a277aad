// What a robot remembers between the turns of a reorientation protocol: the stall timer's hold through an
// align phase (and not through a wait for the token), whether its last push moved anything (immobilised?),
// where it last touched the object (guarded-move), and whether a controller signal answers one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/behaviours/agent_io.hpp"
#include "sim/behaviours/behaviour.hpp"

namespace iinv::sim {
namespace {

// Steps the world with the drive commanded at `speed` (or off when `drive` is false) for `seconds`.
void run_for(PlanarWorld& world, AgentIo& io, double seconds, bool drive, double speed = 0.2) {
  const auto steps = static_cast<int>(seconds / world.time_step() + 0.5);
  for (int i = 0; i < steps; ++i) {
    io.begin_tick();
    if (drive) io.drive(speed);
    io.end_tick();
    world.step();
    io.after_world_step();
  }
}

// A robot at the origin facing +x, with a wall whose face is `gap` ahead of its rim.
struct WallScene {
  explicit WallScene(double gap) {
    const double x = RobotSpec{}.radius + gap + 0.025;
    world.add_wall({x, -1}, {x, 1}, 0.05);
  }
  PlanarWorld world{0.002};
  RobotId robot = world.add_robot(RobotSpec{}, {0, 0, 0});
  Channel channel;
  AgentIo io{"r", world, robot, channel, 1};
};

// A robot touching a wall drives into it: its wheels do not turn, so the stall timer counts the 0.5 s of
// drive (less the first step, which starts the command). An off gap of 0.1 s, under the 0.2 s hold (one
// control period, AgentIo::stall_hold_time), keeps it; a further 0.2 s (0.3 s off in all) clears it.
TEST(ProtocolMemory, StallTimerHoldsThroughAnAlignPhaseOnly) {
  WallScene scene(0.0);
  PlanarWorld& world = scene.world;
  AgentIo& io = scene.io;
  run_for(world, io, 0.5, true);
  const double stalled = io.time_at_force_limit();
  EXPECT_GE(stalled, 0.49);
  run_for(world, io, 0.1, false);
  EXPECT_DOUBLE_EQ(io.time_at_force_limit(), stalled);
  run_for(world, io, 0.2, false);
  EXPECT_DOUBLE_EQ(io.time_at_force_limit(), 0.0);
}

// immobilised? (blocked?, and under one control period, 0.2 s, of free drive since the robot last stood
// still): a robot 0.30 m from a wall drives free for 0.30 / 0.2 = 1.5 s, then stalls; after 0.3 s of stall
// it is blocked but its push moved (not immobilised). After 0.3 s standing still (over the 0.2 s hold) it
// pushes the wall again: stalled from the first step, after 0.3 s it is blocked and immobilised.
TEST(ProtocolMemory, ImmobilisedWhenThePushMovedNothing) {
  WallScene scene(0.30);
  PlanarWorld& world = scene.world;
  AgentIo& io = scene.io;
  const BehaviourRegistry registry = standard_behaviours();
  auto holds = [&](const char* skill) { return registry.make(skill, "")->tick(io) == Status::success; };
  run_for(world, io, 1.5 + 0.35, true);
  EXPECT_TRUE(holds("blocked?"));
  EXPECT_FALSE(holds("immobilised?"));
  run_for(world, io, 0.3, false);
  run_for(world, io, 0.35, true);
  EXPECT_TRUE(holds("blocked?"));
  EXPECT_TRUE(holds("immobilised?"));
}

// guarded-move after a contact break: a robot touching a wall dead ahead (mode 8, bearing 0) backs off
// 7.5 cm (0.5 s at 0.15 m/s) and turns a quarter turn left with the drive off. guarded-move then turns back
// to the last contact's bearing (0, within its 10 degree drive gate) and drives until it touches the wall
// again; along its new heading (+y, parallel to the wall) it would never touch it.
TEST(ProtocolMemory, GuardedMoveHeadsWhereTheBumperLastTouched) {
  WallScene scene(0.0);
  PlanarWorld& world = scene.world;
  AgentIo& io = scene.io;
  run_for(world, io, 0.01, false);
  ASSERT_EQ(io.bumper().mode, 8);
  run_for(world, io, 0.5, true, -0.15);
  for (int i = 0; i < 1000 && io.heading() < std::numbers::pi / 2; ++i) {
    io.begin_tick();
    io.steer(1.0);
    io.end_tick();
    world.step();
    io.after_world_step();
  }
  ASSERT_EQ(io.bumper().mode, 0);
  const BehaviourRegistry registry = standard_behaviours();
  auto move = registry.make("guarded-move", "object");
  move->start(io);
  Status status = Status::running;
  while (status == Status::running && world.time() < 10.0) {
    io.begin_tick();
    status = move->tick(io);
    io.end_tick();
    world.step();
    io.after_world_step();
  }
  EXPECT_EQ(status, Status::success);
  EXPECT_LT(std::abs(io.heading()), radians(10.0));
  EXPECT_NEAR(world.robot_pose(scene.robot).x, 0.0, 0.01);  // the rim back at the wall's face, x = radius
}

// A robot's signal says in its one bit whether it answers the controller (1) or is sent unasked (0): the
// first is unasked; after it takes the controller's signal, its next one answers; the one after that (no
// signal taken in between) is unasked again. Sends are a radio round (0.2 s) apart.
TEST(ProtocolMemory, SignalSaysWhetherItAnswers) {
  PlanarWorld world(0.002);
  const RobotId robot = world.add_robot(RobotSpec{}, {0, 0, 0});
  Channel channel;
  AgentIo io("r1", world, robot, channel, 1);
  AgentIo controller("controller", world, channel, 2);
  io.set_link_targets({"controller"});
  const BehaviourRegistry registry = standard_behaviours();
  auto signal = [&] {
    auto behaviour = registry.make("signal", "");
    behaviour->start(io);
    EXPECT_EQ(behaviour->tick(io), Status::success);
    return channel.sent().back().value;
  };
  EXPECT_EQ(signal(), 0U);
  EXPECT_TRUE(controller.send("r1", "signal", 1, 0));
  EXPECT_TRUE(io.receive("signal"));
  run_for(world, io, 0.2, false);
  EXPECT_EQ(signal(), 1U);
  run_for(world, io, 0.2, false);
  EXPECT_EQ(signal(), 0U);
}

}  // namespace
}  // namespace iinv::sim
