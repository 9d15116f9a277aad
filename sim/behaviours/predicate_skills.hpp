#pragma once
/// The predicate skills: conditions a program asks of its robot's sensors (`if`, `until`).
#include <memory>

#include "sim/behaviours/behaviour.hpp"

namespace iinv::sim {

/// `blocked?`: the drive has been at its force limit for `blocked_time`.
std::unique_ptr<Behaviour> make_blocked(const BehaviourSettings& settings);
/// `end-of-face?`: the bumper touched and has been free for `contact_break_time`.
std::unique_ptr<Behaviour> make_immobilised(const BehaviourSettings& settings);
std::unique_ptr<Behaviour> make_end_of_face(const BehaviourSettings& settings);
/// `active-slip?`: a robot whose drive is not pushing feels its contact slide faster than `slip_speed`.
std::unique_ptr<Behaviour> make_active_slip(const BehaviourSettings& settings);
/// `schedule-done?`: this turn's planned push distance is covered (or its time is up).
std::unique_ptr<Behaviour> make_schedule_done(const BehaviourSettings& settings);

}  // namespace iinv::sim
