#pragma once
// specs/cornell.iinv's Pusher/Steerer protocols, bound for simulation once per test binary.
#include <string>

#include "sim/commands/box_carriers.hpp"

namespace iinv::sim {

inline const ProtocolBinding& cornell_pair(const std::string& protocol = "pusher-steerer") {
  static const BoxCarriers lily = load_box_carriers("test", IINV_SOURCE_DIR "/specs/cornell.iinv", "pusher-steerer");
  static const BoxCarriers camel =
      load_box_carriers("test", IINV_SOURCE_DIR "/specs/cornell.iinv", "pusher-steerer-camel");
  return protocol == "pusher-steerer-camel" ? camel.binding : lily.binding;
}

}  // namespace iinv::sim
