#pragma once
/// A skill's behaviour: started, then ticked once per control step until it succeeds or fails. A predicate
/// skill is a behaviour whose tick answers the question: success = true, failure = false (stateful
/// predicates such as blocked? keep their timers between ticks).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/behaviours/agent_io.hpp"

namespace iinv::sim {

enum class Status { running, success, failure };

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual void start(AgentIo&) {}
  virtual Status tick(AgentIo& io) = 0;
};

/// Makes a behaviour for a skill's label (`goto(corner)` gives "corner"; empty when none).
using BehaviourFactory = std::function<std::unique_ptr<Behaviour>(const std::string& label)>;

/// The behaviours known to the simulator, by the spec's skill name.
class BehaviourRegistry {
 public:
  void add(const std::string& skill_name, BehaviourFactory factory) { factories_[skill_name] = std::move(factory); }
  bool has(const std::string& skill_name) const { return factories_.count(skill_name) != 0; }
  /// Throws std::out_of_range naming the skill when it has no behaviour.
  std::unique_ptr<Behaviour> make(const std::string& skill_name, const std::string& label) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, BehaviourFactory> factories_;
};

/// Tunable constants of the standard behaviours (docs/simulator.md, "Behaviours").
struct BehaviourSettings {
  double push_speed = 0.2;              ///< [m/s] prim-push's commanded speed
  double control_period = 0.2;          ///< [s] one prim-push / align step before the program moves on
  double align_gain = 3.0;              ///< [1/s] heading rate per radian of contact angle
  double blocked_speed_fraction = 0.2;  ///< blocked?: wheel speed below this fraction of the command ...
  double blocked_time = 0.3;            ///< [s] ... for this long
  double slip_speed = 0.005;            ///< [m/s] active-slip?: tangential contact speed threshold
  double jam_settle_rounds = 2.0;       ///< coordinate: stationary robots' reports this many radio rounds
                                        ///< after an activation are still about the previous turn
  double contact_break_time = 0.1;      ///< [s] end-of-face?: no contact for this long after contact
  double search_speed = 0.15;           ///< [m/s] guarded-move, spin, graze
  double spin_rate = 0.8;               ///< [rad/s] spin's turning rate while driving forward
  double graze_angle = 0.35;            ///< [rad] (20 deg) graze's approach angle toward the face
  double graze_back_off = 0.06;         ///< [m] graze backs off this far before turning along the face
  double graze_miss_range = 0.4;        ///< [m] graze: sonar beyond this where the face was = face missed
  double search_timeout = 20.0;         ///< [s] guarded-move / spin / graze give up (failure)
  double goto_tolerance = 0.02;         ///< [m]
  std::uint64_t token_bits = 1;         ///< bits of one token message
  std::uint64_t signal_bits = 1;        ///< bits of one controller signal
  bool steer_reads_odometry = true;     ///< steer measures arc length by odometry (else nominal speed x ticks)
  double steer_heading_gain = 8.0;      ///< [1/s] steer's heading rate per radian of heading error (a stiff servo:
                                        ///< the error closes with a time constant of 1/8 s, under the 0.2 s step)
  double leg_time = 6.0;                ///< [s] leg-over?: the length of one leg of a role-swapping schedule
  double schedule_time_factor = 3.0;    ///< schedule-done?: a turn also ends after this many times its
                                        ///< planned duration (distance / push speed), so a stall cannot hang it
};

/// The registry of every standard skill of the paper (prim-push, align, push-track, steer, goto,
/// guarded-move, spin, graze, active-slip?, blocked?, end-of-face?, pass-token, receive-token, wait) and of
/// the reorientation protocols (schedule-done?, signal, signalled?, coordinate).
BehaviourRegistry standard_behaviours(const BehaviourSettings& settings = {});

}  // namespace iinv::sim
