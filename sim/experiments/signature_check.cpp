#include "sim/experiments/signature_check.hpp"

#include <map>

namespace iinv::sim {

std::vector<std::string> check_run_against_signature(const ProtocolBinding& binding, const calc::Signature& signature,
                                                     const ReorientationOutcome& outcome) {
  std::vector<std::string> violations;
  const calc::ResourceTable& resources = *binding.resources;
  const calc::Protocol& protocol = *binding.protocol;
  for (std::size_t a = 0; a < protocol.agents.size() && a < outcome.resources_used.size(); ++a) {
    const calc::Agent& agent = protocol.agents[a];
    const calc::Cover* cover = a < signature.agents.size() ? &signature.agents[a].cover : nullptr;
    for (const std::string& name : outcome.resources_used[a]) {
      const auto id = resources.find(name);
      if (!id) {
        violations.push_back("agent '" + agent.name + "' used " + name + ", which the spec does not declare");
        continue;
      }
      bool served = false;
      if (cover)
        for (const auto& [server, count] : *cover) served = served || resources.serves(server, *id);
      if (!served)
        violations.push_back("agent '" + agent.name + "' used " + name + ", which its signature (robot " + agent.robot +
                             ", program's demand) does not contain");
    }
  }
  for (const std::string& name : outcome.offboard_used) {
    const auto id = resources.find(name);
    if (!id || protocol.offboard.count(*id) == 0)
      violations.push_back("the run used off-board " + name + ", which protocol '" + protocol.name +
                           "' does not declare");
  }
  // Messages by directed pair; the first message that fits no channel is reported per pair.
  std::map<std::pair<std::string, std::string>, std::pair<std::uint64_t, std::uint64_t>> pairs;  // count, max bits
  for (const Message& m : outcome.messages) {
    auto& entry = pairs[{m.from, m.to}];
    entry.first += 1;
    entry.second = std::max(entry.second, m.bits);
  }
  for (const auto& [pair, stats] : pairs) {
    bool declared = false;
    for (const calc::Channel& channel : protocol.channels) {
      bool forward = channel.from == pair.first;
      bool backward = channel.kind == calc::Channel::Kind::link && channel.multiplicity == 2 &&
                      channel.to.size() == 1 && channel.to[0] == pair.first && channel.from == pair.second;
      bool reaches = false;
      for (const auto& to : channel.to) reaches = reaches || to == pair.second;
      if (((forward && reaches) || backward) && channel.bits >= stats.second) declared = true;
    }
    if (!declared)
      violations.push_back("agent '" + pair.first + "' sent " + std::to_string(stats.first) + " message(s) of up to " +
                           std::to_string(stats.second) + " bit(s) to '" + pair.second +
                           "' on no declared channel of protocol '" + protocol.name + "'");
  }
  return violations;
}

}  // namespace iinv::sim
