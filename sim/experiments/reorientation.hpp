#pragma once
/// Reorienting a large object with 2-3 robots (the paper), driven by a spec protocol: each agent of
/// the protocol runs its own program on a simulated Cornell robot (agents whose robot has no drive, such
/// as the global controller's Host, run without a body), messages go through the counted Channel, and a
/// planner (for protocols whose programs read a plan) computes contact points and push schedules from
/// the object's geometric model. The experimenter (not a robot) stops the robots once the object has
/// turned by the goal; a trial ends when the object has settled, or at the time limit (non-converged).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "calculus/protocol.hpp"
#include "diag/diagnostics.hpp"
#include "scenario/scenario.hpp"
#include "sim/behaviours/behaviour.hpp"
#include "sim/physics/planar_geometry.hpp"
#include "sim/physics/synchro_drive.hpp"

namespace iinv::sim {

/// The static facts the simulator needs about one protocol, checked once before any trial.
struct ProtocolBinding {
  const calc::Protocol* protocol = nullptr;
  const calc::SkillTable* skills = nullptr;
  const calc::ResourceTable* resources = nullptr;
  std::vector<bool> has_body;                           ///< per agent: its robot has a translate motor
  std::vector<std::vector<std::string>> link_targets;   ///< per agent: its links' far ends, in spec order
  std::vector<std::set<std::string>> mechanics_skills;  ///< per agent: skills its body's mechanics realize
  bool uses_plan = false;                               ///< some program reads the planner's output
  std::size_t body_count = 0;
};

/// Binds a protocol for simulation: every primitive skill must have a behaviour (an error naming the
/// skill otherwise), arrays are not simulated, and 1-3 agents must have bodies. Errors go to `diags` at `span`
/// (where the protocol was named); a skill without behaviour at its declaration in `skill_spans`.
std::optional<ProtocolBinding> bind_protocol(const calc::Protocol& protocol, const calc::SkillTable& skills,
                                             const calc::ResourceTable& resources, const BehaviourRegistry& registry,
                                             diag::Diagnostics& diags, diag::Span span,
                                             const std::map<std::string, diag::Span>& skill_spans = {});

struct SceneSample {
  double time = 0.0;
  Pose2 object;
  std::vector<Pose2> robots;
};

/// What one trial did: the task's outcome and what every agent used and sent.
struct ReorientationOutcome {
  std::uint64_t trial = 0;
  bool converged = false;     ///< the object settled (or the programs ended) before the time limit
  bool reached_goal = false;  ///< the experimenter saw the goal orientation and stopped the robots
  bool programs_ended = false;
  double time_to_goal = -1.0;  ///< [s], -1 when never reached
  double end_time = 0.0;       ///< [s] simulated
  Pose2 final_displacement;    ///< object pose relative to its start: dx, dy, and the rotation (unwrapped)
  double floor_friction = 0.0;
  double contact_friction = 0.0;
  std::vector<std::set<std::string>> resources_used;  ///< per agent, spec resource names
  std::set<std::string> offboard_used;                ///< planner, geo-model when the planner ran
  std::vector<Message> messages;
  std::vector<std::string> behaviour_failures;            ///< "agent: program failed at t"
  std::vector<SceneSample> trajectory;                    ///< when recorded
  std::vector<std::pair<double, double>> rotation_curve;  ///< (t, rotation) every recorded sample
};

/// One trial of a bound protocol under a scenario; deterministic in (settings.seed, trial).
class ReorientationTrial {
 public:
  ReorientationTrial(const ProtocolBinding& binding, const ScenarioSettings& settings, std::uint64_t trial,
                     const BehaviourRegistry& registry, bool with_agents = true, double record_interval = 0.0);
  ~ReorientationTrial();

  /// One control tick and one world step; then the experimenter's checks.
  void step();
  /// The same step with the robots' motors set to `commands` (one per body, in agent order) in place of
  /// what the programs would command: replays another trial's wheel_commands() in a trial built without
  /// agents, which then moves exactly as that trial did with none of its behaviours running.
  void step_replaying(const std::vector<WheelCommand>& commands);
  /// What each body's motors were commanded in the last step, in agent order.
  std::vector<WheelCommand> wheel_commands() const;
  /// Steps until the trial is over (settled or the time limit).
  void run();
  bool finished() const;
  ReorientationOutcome outcome() const;
  std::uint64_t steps() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs one trial to its end.
ReorientationOutcome run_reorientation_trial(const ProtocolBinding& binding, const ScenarioSettings& settings,
                                             std::uint64_t trial, const BehaviourRegistry& registry,
                                             double record_interval = 0.0);

}  // namespace iinv::sim
