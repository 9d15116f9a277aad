#include "sim/experiments/back_and_fill.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include "sim/experiments/contact_referee.hpp"
#include "sim/experiments/signature_check.hpp"
#include "sim/physics/planar_world.hpp"
#include "sim/physics/random.hpp"
#include "sim/program/program_runner.hpp"

namespace iinv::sim {

namespace {

RobotSpec lily(double backdrive_force) {
  RobotSpec robot;
  robot.name = "Lily";
  robot.rolling_resistance = backdrive_force;
  return robot;
}

}  // namespace

BackAndFillResult run_back_and_fill_trial(const ProtocolBinding& binding, const calc::Signature& signature,
                                          const BackAndFillSettings& settings, std::uint64_t seed) {
  const PusherSteererSettings& pair = settings.pair;
  BehaviourSettings behaviour_settings;
  behaviour_settings.push_speed = pair.push_speed;
  behaviour_settings.leg_time = settings.leg_time;
  // cornell.iinv's steer uses rotate-motor and path-info only; on straight legs arc length does not matter.
  behaviour_settings.steer_reads_odometry = false;
  const BehaviourRegistry registry = standard_behaviours(behaviour_settings);

  Random random(seed);
  PlanarWorld world(pair.time_step);
  BoxSpec box;
  box.width = settings.box.w;
  box.length = settings.box.l;
  box.mass = settings.box.mass;
  box.floor_friction = random.uniform(pair.floor_friction_low, pair.floor_friction_high);
  box.contact_friction = random.uniform(pair.contact_friction_low, pair.contact_friction_high);
  const ObjectId box_id = world.add_box(box, {0, 0, 0});
  // Agent 0 in front facing the box (-x), agent 1 behind it facing +x: as the Steerer and the Pusher of
  // the fixed pair, before the first swap.
  const RobotSpec robot = lily(pair.steerer_backdrive_force);
  const double reach = box.width / 2.0 + robot.radius + 0.002;
  const double noise = pair.start_heading_noise;
  std::vector<RobotId> robots{world.add_robot(robot, {reach, 0.0, std::numbers::pi + random.uniform(-noise, noise)}),
                              world.add_robot(robot, {-reach, random.uniform(-pair.start_offset, pair.start_offset),
                                                      random.uniform(-noise, noise)})};

  Channel channel;
  const calc::Protocol& protocol = *binding.protocol;
  std::vector<std::unique_ptr<AgentIo>> ios;
  std::vector<std::unique_ptr<ProgramRunner>> runners;
  for (std::size_t a = 0; a < 2; ++a) {
    ios.push_back(
        std::make_unique<AgentIo>(protocol.agents[a].name, world, robots[a], channel, splitmix64(seed ^ (a + 1))));
    PathInfo path;  // back and forth along a straight line: every leg's curvature is 0
    path.curvature = [](double) { return 0.0; };
    path.length = 1e9;
    path.nominal_speed = pair.push_speed;
    ios.back()->set_path(path);
    ios.back()->set_link_targets(binding.link_targets[a]);
    runners.push_back(std::make_unique<ProgramRunner>(protocol.agents[a].program, skill_lookup(*binding.skills),
                                                      registry, binding.mechanics_skills[a]));
  }

  ContactReferee referee(robots[0], pair.steerer_contact_timeout, robots[1], pair.steerer_contact_timeout);
  BackAndFillResult result;
  Leg leg{world.object_pose(box_id).x, 0.0, 0.0};
  const auto steps_per_leg = static_cast<long>(std::llround(settings.leg_time / pair.time_step));
  for (long step = 1; step <= steps_per_leg * settings.legs; ++step) {
    for (auto& io : ios) io->begin_tick();
    for (std::size_t a = 0; a < 2; ++a)
      if (!runners[a]->finished()) runners[a]->tick(*ios[a]);
    for (auto& io : ios) io->end_tick();
    world.step();
    for (auto& io : ios) io->after_world_step();
    if (pair.record_trajectory && step % std::max(1L, std::lround(pair.record_interval / pair.time_step)) == 0)
      result.trajectory.push_back(
          {world.time(), world.object_pose(box_id), world.robot_pose(robots[1]), world.robot_pose(robots[0])});
    // The swap itself is a moment without contact on the side that stops pushing: the referee allows it
    // the Steerer's 0.5 s, as for the fixed pair.
    if (referee.lost(world)) {
      result.lost_control = true;
      break;
    }
    if (step % steps_per_leg == 0) {
      const Pose2 pose = world.object_pose(box_id);
      leg.end_x = pose.x;
      leg.end_theta = pose.theta;
      result.legs.push_back(leg);
      leg = {pose.x, 0.0, 0.0};
    }
  }
  result.simulated_time = world.time();
  for (const auto& io : ios) result.record.resources_used.push_back(io->resources_used());
  result.record.messages = channel.sent();
  result.signature_violations = check_run_against_signature(binding, signature, result.record);
  return result;
}

}  // namespace iinv::sim
