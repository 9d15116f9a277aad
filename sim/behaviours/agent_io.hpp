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
  double nominal_speed = 0.2;  ///< [m/s] used when the agent has no odometry to measure arc length
  int good_mode_low = 1;       ///< the S-curve's contact-mode restriction: follow the path only in
  int good_mode_high = 15;     ///< modes [low, high], otherwise drive straight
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
inline constexpr const char* geometric_model = "geo-model";
inline constexpr const char* slip_sensor = "slip-sensor";
inline constexpr const char* force_sensor = "force-sensor";
inline constexpr const char* radio = "radio";
inline constexpr const char* schedule = "schedule";
inline constexpr const char* global_controller = "global-ctl";
}  // namespace used

/// One robot's part of a planner's push-tracking schedule: the distance [m] to push in each of its turns.
struct PushSchedule {
  std::vector<double> push_distances;
};

class AgentIo {
 public:
  AgentIo(std::string agent_name, PlanarWorld& world, RobotId robot, Channel& channel, std::uint64_t seed,
          OdometrySpec odometry_spec = {}, SonarSpec sonar_spec = {});
  /// An agent without a body in the world (a global controller on its host): it can only compute and talk.
  AgentIo(std::string agent_name, PlanarWorld& world, Channel& channel, std::uint64_t seed);

  const std::string& name() const { return name_; }
  bool has_body() const { return robot_.has_value(); }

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
  /// Contact debounce of the bumper: seconds since the bumper last touched (infinite if it never did).
  double time_since_contact();
  /// The bumper's last non-zero contact mode (0 if it never touched).
  int last_contact_mode();
  /// How far the robot must turn [rad] to face where its bumper last touched (the last contact's bumper
  /// angle, less the turn since, from the steering encoder); 0 before any contact.
  double turn_to_last_contact();
  /// Steering encoder and bumper together: how far the robot has turned [rad, counter-clockwise positive]
  /// during its current (or last) contact episode, from the contact's onset to its last touch. A robot
  /// tracking a face turns with it, so the sign says which way the object turned under its push.
  double turn_during_contact();
  /// Slip sensor: relative tangential speed at the contact [m/s] (0 without contact), the peak of the
  /// last slip_hold_time seconds.
  double contact_slip_speed();
  static constexpr double slip_hold_time = 0.4;  ///< [s] two control periods
  /// The stall timer holds through a drive-off gap this long (push-track's align phase, one control period)
  /// and clears after a longer one: a robot that stood still for a while has no stall to report.
  static constexpr double stall_hold_time = 0.2;  ///< [s] one control period
  /// Force sensor: how long the drive has been at its force limit while commanded [s].
  double time_at_force_limit();
  /// Force sensor and drive encoder: how long the drive has run free (commanded, wheels turning) since the
  /// robot last stood still for longer than stall_hold_time [s].
  double free_drive_time();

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
  void set_schedule(PushSchedule schedule) { schedule_ = std::move(schedule); }
  /// The planner's schedule for this robot (records `schedule`); nullptr when it was given none.
  const PushSchedule* schedule();
  /// Which turn of the schedule comes next (advanced by schedule-done?).
  std::size_t schedule_step() const { return schedule_step_; }
  void advance_schedule() { ++schedule_step_; }
  /// Marks the agent's own controller program as used (the global controller's loop).
  void use_controller() { used_.insert(used::global_controller); }

  // Communication.
  /// Sends over the radio; false when this agent already sent to `to` in the current round (a channel
  /// carries one message per round), so the caller retries next tick.
  bool send(const std::string& to, const std::string& label, std::uint64_t bits, std::uint64_t value = 0);
  bool receive(const std::string& label);
  std::optional<Message> receive_message(const std::string& label);
  /// Whether this agent took a message labelled `label` since it last sent one with that label: the
  /// program's own memory of whether it is answering a message or speaking unasked.
  bool answering(const std::string& label) const { return answering_.count(label) != 0; }
  /// The radio's round [s]: one message per channel per round.
  void set_round(double seconds) { round_ = seconds; }
  double round() const { return round_; }
  /// The radio's time stamp of this agent's last message (the medium's, not the agent's clock).
  double last_send_time() const { return last_send_time_; }
  /// Agents this one has a link to, in the spec's order (its wiring, not a sensor).
  void set_link_targets(std::vector<std::string> targets) { link_targets_ = std::move(targets); }
  const std::vector<std::string>& link_targets() const { return link_targets_; }
  /// Stops every motor for good (the experimenter's stop once the task is done).
  void halt() { halted_ = true; }
  bool halted() const { return halted_; }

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
  std::optional<RobotId> robot_;
  Channel& channel_;
  Random random_;
  std::optional<Odometry> odometry_;
  SonarSpec sonar_spec_;
  std::optional<PathInfo> path_;
  std::map<std::string, Pose2> goals_;
  std::set<std::string> used_;
  double commanded_speed_ = 0.0;
  bool drive_commanded_ = false;
  bool drive_in_effect_ = false;
  bool steer_commanded_ = false;
  std::optional<BumperReading> bumper_cache_;
  std::optional<PushSchedule> schedule_;
  std::size_t schedule_step_ = 0;
  double round_ = 0.2;
  double last_send_time_ = 0.0;
  std::map<std::string, double> last_sent_;
  std::set<std::string> answering_;
  std::vector<std::string> link_targets_;
  bool halted_ = false;
  // Sensor circuits that run every step whether or not a behaviour reads them (debounce, stall timer).
  bool had_contact_ = false;
  int last_contact_mode_ = 0;
  double last_contact_time_ = 0.0;
  double slip_speed_ = 0.0;
  double unwrapped_heading_ = 0.0;
  double previous_heading_ = 0.0;
  double contact_onset_heading_ = 0.0;
  double last_contact_bearing_ = 0.0;  // unwrapped heading plus the bumper angle, at the last contact
  double contact_turn_ = 0.0;
  double slip_peak_time_ = 0.0;
  double stall_time_ = 0.0;
  double last_drive_time_ = 0.0;
  double free_drive_time_ = 0.0;
};

}  // namespace iinv::sim
