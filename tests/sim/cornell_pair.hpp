#pragma once
// specs/cornell.iinv's Pusher/Steerer protocols, bound for simulation once per test binary.
#include <string>

#include "sim/campaign/box_carriers.hpp"

namespace iinv::sim {

inline const ProtocolBinding& cornell_pair(const std::string& protocol = "pusher-steerer") {
  // .value(): a bundled spec that stops binding throws here, failing every test that uses it.
  static const BoxCarriers lily =
      load_box_carriers("test", IINV_SOURCE_DIR "/specs/cornell.iinv", "pusher-steerer").value();
  static const BoxCarriers camel =
      load_box_carriers("test", IINV_SOURCE_DIR "/specs/cornell.iinv", "pusher-steerer-camel").value();
  return protocol == "pusher-steerer-camel" ? camel.binding : lily.binding;
}

}  // namespace iinv::sim
