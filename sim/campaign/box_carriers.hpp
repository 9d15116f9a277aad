#pragma once
/// The two-agent protocols that carry a box between them (Pusher/Steerer, role swapping), loaded from a
/// spec file and bound for simulation (`iinv sim arc|scurve|swap`).
#include <memory>
#include <optional>
#include <string>

#include "calculus/signature.hpp"
#include "sim/campaign/campaign.hpp"

namespace iinv::sim {

struct BoxCarriers {
  std::unique_ptr<LoadedSpec> spec;
  ProtocolBinding binding;  ///< points into *spec
  calc::Signature signature;
};

/// `protocol` of `file`, which must have exactly two agents with bodies; otherwise nullopt, the errors
/// printed on stderr (located on the command line `iinv sim COMMAND -f FILE PROTOCOL`): an input error.
std::optional<BoxCarriers> load_box_carriers(const std::string& command, const std::string& file,
                                             const std::string& protocol);

}  // namespace iinv::sim
