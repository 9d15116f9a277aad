#pragma once
/// Random spec texts for property tests: resources with `provides` chains (and the odd cycle) and costs,
/// robots, primitive and composite skills, protocols with agents, arrays, off-board uses and channels.
/// Small enough that brute force over every agent's covers stays quick.
#include <cstdint>
#include <string>

#include "driver/check.hpp"

namespace iinv::testing {

/// A spec from a seed; the same seed always gives the same text. Protocols are named P0, P1, P2.
std::string random_spec(std::uint64_t seed);

/// Loads a random spec; agents whose robot cannot meet their demand are moved to the robot `Full`,
/// which carries plenty of everything, so every seed gives a program without input errors.
driver::CheckedProgram load_random_spec(std::uint64_t seed);

}  // namespace iinv::testing
