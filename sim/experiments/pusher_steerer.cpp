#include "sim/experiments/pusher_steerer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>

#include "sim/behaviours/behaviour.hpp"
#include "sim/experiments/contact_referee.hpp"
#include "sim/physics/planar_world.hpp"
#include "sim/physics/random.hpp"
#include "sim/program/program_runner.hpp"
#include "sim/sensors/bumper.hpp"

namespace iinv::sim {

namespace {

struct Scene {
  std::unique_ptr<PlanarWorld> world;
  ObjectId box = 0;
  RobotId pusher = 0, steerer = 0;
  Channel channel;
  std::unique_ptr<AgentIo> pusher_io, steerer_io;
  std::unique_ptr<ProgramRunner> pusher_runner, steerer_runner;
  Vec2 steerer_start;
};

// Box centred at the origin, travel along +x; the Pusher behind facing +x, the Steerer in front facing
// the box (-x), so the box pushes it backwards along its heading.
void build_scene(Scene& scene, const PusherSteererSettings& settings, const ArcBox& box_size,
                 std::function<double(double)> curvature, int good_low, int good_high, std::uint64_t seed,
                 const ProtocolBinding& binding, const BehaviourRegistry& registry) {
  // A Pusher whose body's mechanics realize align has a flat bumper (Camel's line contact).
  const bool flat_pusher = binding.mechanics_skills[0].count("align") != 0;
  Random random(seed);
  scene.world = std::make_unique<PlanarWorld>(settings.time_step);
  BoxSpec box;
  box.width = box_size.w;
  box.length = box_size.l;
  box.mass = box_size.mass;
  box.floor_friction = random.uniform(settings.floor_friction_low, settings.floor_friction_high);
  box.contact_friction = random.uniform(settings.contact_friction_low, settings.contact_friction_high);
  scene.box = scene.world->add_box(box, {0, 0, 0});
  RobotSpec wheels;
  wheels.traction = settings.traction;
  wheels.wheel_friction = settings.wheel_friction;
  wheels.mass = settings.robot_mass;
  wheels.drive_force_limit = settings.drive_force;
  wheels.drive_free_speed = settings.drive_free_speed;
  wheels.cornering_stiffness = settings.cornering_stiffness;
  wheels.relaxation_length = settings.relaxation_length;
  RobotSpec pusher = wheels;
  pusher.name = binding.protocol->agents[0].robot;
  pusher.bumper = flat_pusher ? BumperShape::flat : BumperShape::semicircular;
  const double pusher_reach =
      pusher.radius + (flat_pusher ? pusher.flat_bumper_thickness / 2.0 + pusher.radius * 0.0 : 0.0);
  const double pusher_x =
      -box.width / 2.0 - (flat_pusher ? pusher.radius / 2.0 + pusher.flat_bumper_thickness : pusher_reach) - 0.002;
  scene.pusher =
      scene.world->add_robot(pusher, {flat_pusher ? pusher_x - pusher.radius / 2.0 + 0.0 : pusher_x,
                                      random.uniform(-settings.start_offset, settings.start_offset),
                                      random.uniform(-settings.start_heading_noise, settings.start_heading_noise)});
  RobotSpec steerer = wheels;
  steerer.name = binding.protocol->agents[1].robot;
  steerer.rolling_resistance = settings.steerer_backdrive_force;
  const double steerer_x = box.width / 2.0 + steerer.radius + 0.002;
  scene.steerer = scene.world->add_robot(
      steerer,
      {steerer_x, 0.0, std::numbers::pi + random.uniform(-settings.start_heading_noise, settings.start_heading_noise)});
  scene.steerer_start = {steerer_x, 0.0};

  const auto& agents = binding.protocol->agents;
  scene.pusher_io =
      std::make_unique<AgentIo>(agents[0].name, *scene.world, scene.pusher, scene.channel, splitmix64(seed ^ 1));
  scene.steerer_io =
      std::make_unique<AgentIo>(agents[1].name, *scene.world, scene.steerer, scene.channel, splitmix64(seed ^ 2));
  PathInfo path;
  path.curvature = std::move(curvature);
  path.length = 1e9;
  path.nominal_speed = settings.push_speed;
  path.good_mode_low = good_low;
  path.good_mode_high = good_high;
  scene.steerer_io->set_path(path);
  const SkillLookup skills = skill_lookup(*binding.skills);
  scene.pusher_runner =
      std::make_unique<ProgramRunner>(agents[0].program, skills, registry, binding.mechanics_skills[0]);
  scene.steerer_runner =
      std::make_unique<ProgramRunner>(agents[1].program, skills, registry, binding.mechanics_skills[1]);
}

void step_scene(Scene& scene) {
  scene.pusher_io->begin_tick();
  scene.steerer_io->begin_tick();
  scene.pusher_runner->tick(*scene.pusher_io);
  scene.steerer_runner->tick(*scene.steerer_io);
  scene.pusher_io->end_tick();
  scene.steerer_io->end_tick();
  scene.world->step();
  scene.pusher_io->after_world_step();
  scene.steerer_io->after_world_step();
}

// The run's eye on the robots' wheels: the Steerer's total side-slip (sliding beyond its tyres' slip-angle
// drift) and how long the Pusher's drive has been stalled (wheel speed under 20 % of its command) or
// spinning (traction saturated).
struct WheelWatch {
  double side_slip = 0.0, drift = 0.0, slip_angle_time = 0.0, stalled_for = 0.0, spin_time = 0.0;
  void update(Scene& scene) {
    PlanarWorld& world = *scene.world;
    const double dt = world.time_step();
    const Pose2 steerer = world.robot_pose(scene.steerer);
    const Twist2 twist = planar_twist(world.robot_body(scene.steerer));
    const double across = -twist.vx * std::sin(steerer.theta) + twist.vy * std::cos(steerer.theta);
    const SynchroDriveConstraint& steerer_wheels = world.wheels(scene.steerer);
    side_slip += std::abs(across - steerer_wheels.elastic_side_speed()) * dt;
    drift += std::abs(across) * dt;
    slip_angle_time += std::abs(steerer_wheels.slip_angle()) * dt;
    SynchroDriveConstraint& drive = world.wheels(scene.pusher);
    const bool stalled = drive.drive_on() && drive.commanded_speed() > 0.0 &&
                         world.robot_wheel_speed(scene.pusher) < 0.2 * drive.commanded_speed();
    // The stall clock pauses in steps without drive command (align's), as the force sensor does.
    if (stalled) stalled_for += dt;
    else if (drive.drive_on()) stalled_for = 0.0;
    if (drive.traction_saturated()) spin_time += dt;
  }
};

void record(const Scene& scene, const PusherSteererSettings& settings, std::vector<TrajectorySample>& out) {
  if (!settings.record_trajectory) return;
  const double t = scene.world->time();
  if (!out.empty() && t - out.back().time < settings.record_interval - 1e-9) return;
  out.push_back({t, scene.world->object_pose(scene.box), scene.world->robot_pose(scene.pusher),
                 scene.world->robot_pose(scene.steerer)});
}

}  // namespace

ArcResult run_arc_trial(const ProtocolBinding& binding, const PusherSteererSettings& settings, const ArcBox& box,
                        double radius, std::uint64_t seed) {
  BehaviourSettings behaviour_settings;
  behaviour_settings.push_speed = settings.push_speed;
  const BehaviourRegistry registry = standard_behaviours(behaviour_settings);
  Scene scene;
  build_scene(
      scene, settings, box, [radius](double) { return 1.0 / radius; }, 1, 15, seed, binding, registry);
  // Counter-clockwise: the circle's centre is R to the left of the Steerer's start, whose motion is +x.
  const Vec2 centre{scene.steerer_start.x, scene.steerer_start.y + radius};
  ContactReferee referee(scene.steerer, settings.steerer_contact_timeout, scene.pusher,
                         settings.pusher_contact_timeout);
  ArcResult result;
  auto box_angle = [&] {
    const Pose2 pose = scene.world->object_pose(scene.box);
    return std::atan2(pose.y - centre.y, pose.x - centre.x);
  };
  double previous_angle = box_angle();
  double swept = 0.0;
  WheelWatch wheels;
  const double time_limit =
      1.5 * (settings.cap_degrees / 360.0) * 2.0 * std::numbers::pi * radius / settings.push_speed;
  while (scene.world->time() < time_limit) {
    step_scene(scene);
    record(scene, settings, result.trajectory);
    const double angle = box_angle();
    swept += wrap_angle(angle - previous_angle);
    previous_angle = angle;
    const Pose2 steerer_pose = scene.world->robot_pose(scene.steerer);
    const double radius_error = std::abs(std::hypot(steerer_pose.x - centre.x, steerer_pose.y - centre.y) - radius);
    result.steerer_radius_error = std::max(result.steerer_radius_error, radius_error);
    wheels.update(scene);
    if (degrees(swept) >= settings.cap_degrees) {
      result.capped = true;
      result.ending = ArcEnding::capped;
      break;
    }
    if (radius_error > settings.stray_tolerance) {
      result.ending = ArcEnding::strayed;
      break;
    }
    if (referee.lost(*scene.world)) {
      result.ending = referee.first_lost() ? ArcEnding::steerer_lost_contact : ArcEnding::pusher_lost_contact;
      break;
    }
    if (wheels.side_slip > settings.slip_limit) {
      result.ending = ArcEnding::steerer_slipped;
      break;
    }
    if (wheels.stalled_for > settings.stall_time) {
      result.ending = ArcEnding::pusher_stalled;
      break;
    }
  }
  result.steerer_side_slip = wheels.side_slip;
  result.steerer_drift = wheels.drift;
  result.steerer_mean_slip_angle = scene.world->time() > 0.0 ? wheels.slip_angle_time / scene.world->time() : 0.0;
  result.pusher_spin_time = wheels.spin_time;
  result.degrees = std::min(std::max(0.0, degrees(swept)), settings.cap_degrees);
  result.simulated_time = scene.world->time();
  return result;
}

SCurveResult run_scurve_trial(const ProtocolBinding& binding, const PusherSteererSettings& settings, const ArcBox& box,
                              double radius, int good_mode_low, int good_mode_high, std::uint64_t seed) {
  BehaviourSettings behaviour_settings;
  behaviour_settings.push_speed = settings.push_speed;
  const BehaviourRegistry registry = standard_behaviours(behaviour_settings);
  const double semicircle = std::numbers::pi * radius;
  Scene scene;
  // Alternating counter-clockwise and clockwise semicircles of the Steerer's own arc length.
  build_scene(
      scene, settings, box,
      [radius, semicircle](double s) { return (static_cast<long>(s / semicircle) % 2 == 0 ? 1.0 : -1.0) / radius; },
      good_mode_low, good_mode_high, seed, binding, registry);
  ContactReferee referee(scene.steerer, settings.steerer_contact_timeout, scene.pusher,
                         settings.pusher_contact_timeout);
  SCurveResult result;
  const double goal_distance = std::min(4.0 * semicircle, 9.0);
  Pose2 previous = scene.world->object_pose(scene.box);
  // The turn is summed with its sign within each semicircle of the box's path and only then made positive:
  // the box wiggles about its path with the Pusher's push/align period (0.4 s, 8 cm), and summing the
  // chords' absolute turns counted that wiggle as turning (0.9-1.0 m "achieved" on a 1.5 m S-curve).
  double turned = 0.0, segment_turn = 0.0, previous_direction = 0.0;
  long segment = 0;
  bool have_direction = false;
  const double time_limit = 2.0 * goal_distance / settings.push_speed;
  double contact_steps = 0.0, outside_steps = 0.0;
  while (scene.world->time() < time_limit) {
    step_scene(scene);
    record(scene, settings, result.trajectory);
    // The experimenter's record of whether the band binds (read from Bullet, not the Steerer's sensor).
    const int mode = read_bumper(*scene.world, scene.steerer).mode;
    if (mode != 0) {
      contact_steps += 1.0;
      if (mode < good_mode_low || mode > good_mode_high) outside_steps += 1.0;
      result.widest_mode_offset = std::max(result.widest_mode_offset, std::abs(mode - 8));
    }
    const Pose2 pose = scene.world->object_pose(scene.box);
    const double step = std::hypot(pose.x - previous.x, pose.y - previous.y);
    // Chords of 5 cm: the direction of 0.1 mm steps is mostly contact jitter, and summing its absolute
    // changes made a 1.5 m S-curve look like 0.1-0.2 m turns.
    if (step > 0.05) {
      const double direction = std::atan2(pose.y - previous.y, pose.x - previous.x);
      if (have_direction) segment_turn += wrap_angle(direction - previous_direction);
      previous_direction = direction;
      have_direction = true;
      result.distance += step;
      previous = pose;
      if (static_cast<long>(result.distance / semicircle) != segment) {
        turned += std::abs(segment_turn);
        segment_turn = 0.0;
        segment = static_cast<long>(result.distance / semicircle);
      }
    }
    if (result.distance >= goal_distance) {
      result.completed = true;
      break;
    }
    if (referee.lost(*scene.world)) break;
  }
  turned += std::abs(segment_turn);
  result.achieved_radius = turned > 0.0 ? result.distance / turned : 0.0;
  result.outside_band = contact_steps > 0.0 ? outside_steps / contact_steps : 0.0;
  return result;
}

const char* arc_ending_name(ArcEnding ending) {
  switch (ending) {
    case ArcEnding::capped: return "capped";
    case ArcEnding::steerer_lost_contact: return "steerer lost contact";
    case ArcEnding::pusher_lost_contact: return "pusher lost contact";
    case ArcEnding::strayed: return "strayed";
    case ArcEnding::steerer_slipped: return "steerer slipped";
    case ArcEnding::pusher_stalled: return "pusher stalled";
    case ArcEnding::time_limit: return "time limit";
  }
  return "time limit";
}

std::vector<ArcBox> paper_arc_boxes() { return {{0.51, 0.58, 3.0}, {0.35, 0.23, 2.0}, {0.33, 0.58, 4.0}}; }
std::vector<double> paper_arc_radii() { return {1.0, 1.5, 2.0, 2.5}; }

}  // namespace iinv::sim
