#pragma once
/// The communication skills: tokens passed round a ring, signals to and from a global controller, and the
/// controller's own loop. Each message costs its bits on the link it travels.
#include <memory>
#include <string>

#include "sim/behaviours/behaviour.hpp"

namespace iinv::sim {

/// `pass-token`: hands the token to the label's agent, or to the successor on the agent's ring.
std::unique_ptr<Behaviour> make_pass_token(const BehaviourSettings& settings, const std::string& label);
/// `receive-token`: a predicate, the token has arrived (and is taken).
std::unique_ptr<Behaviour> make_receive_token();
/// `signal`: a robot's signal to the global controller, retried until the radio round allows it.
std::unique_ptr<Behaviour> make_signal(const BehaviourSettings& settings);
/// `signalled?`: a predicate, the controller's signal has arrived (and is taken).
std::unique_ptr<Behaviour> make_signalled();
/// `coordinate`: the global controller's loop, activating robots in schedule order.
std::unique_ptr<Behaviour> make_coordinate(const BehaviourSettings& settings);

}  // namespace iinv::sim
