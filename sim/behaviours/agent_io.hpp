#pragma once
/// What one agent's behaviours may touch: its own sensors and effectors, its a priori state (path, a
/// planner's goals), its clock and the channel. Every access records the resource it used, so a run
/// reports the resources each agent actually used (docs/simulator.md maps these names to the specs').
/// Behaviours get no other handle on the world: reading ground truth is impossible by construction.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sim/behaviours/channel.hpp"
#include "sim/physics/planar_world.hpp"
#include "sim/physics/random.hpp"
#include "sim/sensors/bumper.hpp"
#include "sim/sensors/odometry.hpp"
#include "sim/sensors/sonar.hpp"

namespace iinv::sim {

/// A path known a priori (path-info): curvature [1/m] as a function of arc length [m].
struct PathInfo {
  std::function<double(double arc_length)> curvature;
  double length = 0.0;
  double nominal_speed = 0.2;   ///< [m/s] used when the agent has no odometry to measure arc length
  int good_mode_low = 1;        ///< the S-curve's contact-mode restriction: follow the path only in
  int good_mode_high = 15;      ///< modes [low, high], otherwise drive straight
};

/// The resource names a run records (docs/simulator.md, "Resources").
namespace used {
inline constexpr const char* bumper = "bumper-8";
inline constexpr const char* sonar = "sonar";
inline constexpr const char* odometry = "odometry";
inline constexpr const char* translate_motor = "translate-motor";
inline constexpr const char* rotate_motor = "rotate-motor";
inline constexpr const char* path_info = "path-info";
inline constexpr const char* clock = "clock";
inline constexpr const char* geometric_model = "geometric-model";
}  // namespace used

class AgentIo {
 public:
  AgentIo(std::string agent_name, PlanarWorld& world, RobotId robot, Channel& channel, std::uint64_t seed,
          OdometrySpec odometry_spec = {}, SonarSpec sonar_spec = {});

  const std::string& name() const { return name_; }

  // Sensors.
  BumperReading bumper();
  double sonar(double relative_angle);
  Pose2 odometry_pose();
  double odometry_distance();
  double clock();
  /// Drive-wheel encoder: speed along the heading (the drive motor's own measurement).
  double wheel_speed();
  /// Steering encoder: the wheels' heading relative to the start, plus the start's a priori heading.
  double heading();

  // Effectors (reset to "unpowered" before every control tick).
  void drive(double speed);
  void steer(double rate);
  void hold_heading();
  /// The drive command in effect during the last world step (a predicate ticks before this tick's commands).
  double commanded_speed() const { return commanded_speed_; }
  bool drive_in_effect() const { return drive_in_effect_; }

  // A priori state and off-board models.
  void set_path(PathInfo path) { path_ = std::move(path); }
  const PathInfo* path();
  void set_goal(const std::string& label, Pose2 goal) { goals_[label] = goal; }
  std::optional<Pose2> goal(const std::string& label);

  // Communication.
  void set_ring_successor(std::string next) { successor_ = std::move(next); }
  const std::string& ring_successor() const { return successor_; }
  void send(const std::string& to, const std::string& label, std::uint64_t bits);
  bool receive(const std::string& label);

  /// Per-step bookkeeping, in this order: before behaviours tick, after they ticked (unpowers the motors
  /// nobody commanded), after the world stepped.
  void begin_tick();
  void end_tick();
  void after_world_step();

  const std::set<std::string>& resources_used() const { return used_; }
  double time_step() const { return world_.time_step(); }

 private:
  std::string name_;
  PlanarWorld& world_;
  RobotId robot_;
  Channel& channel_;
  Random random_;
  Odometry odometry_;
  SonarSpec sonar_spec_;
  std::optional<PathInfo> path_;
  std::map<std::string, Pose2> goals_;
  std::string successor_;
  std::set<std::string> used_;
  double commanded_speed_ = 0.0;
  bool drive_commanded_ = false;
  bool drive_in_effect_ = false;
  bool steer_commanded_ = false;
  std::optional<BumperReading> bumper_cache_;
};

}  // namespace iinv::sim
