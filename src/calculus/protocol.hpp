#pragma once
/// Elaborated protocols: agents on robots running programs, off-board resources, channels, couplings.
#include <cstdint>
#include <string>
#include <vector>

#include "calculus/skills.hpp"

namespace iinv::calc {

/// An agent, or a whole array of identical elements (`count` > 1 or `is_array`).
struct Agent {
  std::string name;
  std::uint64_t count = 1;
  bool is_array = false;
  std::string robot;
  ResourceCounts inventory;  // the robot's instances, per body
  Program program;
};

/// One channel statement's channels: `multiplicity` channels of `bits` bits each.
struct Channel {
  enum class Kind { link, broadcast };
  Kind kind = Kind::link;
  std::uint64_t bits = 0;
  std::uint64_t multiplicity = 1;
  std::string label;
  std::string from;
  std::vector<std::string> to;
};

/// `couple A, B through OBJECT`: synchronised through the task mechanics, no messages.
struct Coupling {
  std::vector<std::string> agents;
  std::string object;
};

struct Protocol {
  std::string name;
  std::vector<Agent> agents;
  ResourceCounts offboard;  // the protocol's `uses`
  std::vector<Channel> channels;
  std::vector<Coupling> couplings;
  bool is_skill = false;  // a bare skill used as a one-agent protocol
};

}  // namespace iinv::calc
