#include "calculus/signature.hpp"

namespace iinv::calc {

ResourceCounts Signature::pool() const {
  ResourceCounts out;
  for (const AgentSignature& a : agents) {
    for (const auto& [id, n] : a.cover) out[id] += n * a.agent->count;
  }
  return out;
}

std::uint64_t Signature::bits_per_round() const {
  std::uint64_t sum = 0;
  for (const Channel& c : protocol->channels) sum += c.bits * c.multiplicity;
  return sum;
}

std::uint64_t Signature::channel_count() const {
  std::uint64_t sum = 0;
  for (const Channel& c : protocol->channels) sum += c.multiplicity;
  return sum;
}

std::uint64_t Signature::state_bits(const ResourceTable& resources) const {
  std::uint64_t sum = 0;
  for (const auto& [id, n] : pool()) {
    if (resources[id].kind == Kind::state) sum += resources[id].bits * n;
  }
  for (const auto& [id, n] : protocol->offboard) {
    if (resources[id].kind == Kind::state) sum += resources[id].bits * n;
  }
  return sum;
}

Signature signature(const ResourceTable& resources, const SkillTable& skills, const Protocol& protocol,
                    CoverMemo* memo) {
  Signature sig;
  sig.protocol = &protocol;
  for (const Agent& agent : protocol.agents) {
    AgentSignature a;
    a.agent = &agent;
    a.demand = peak_demand(resources, skills, agent.program, agent.inventory);
    SignatureCover sc = signature_cover_of(resources, a.demand, agent.inventory, memo);
    if (sc.cover) a.cover = *sc.cover;
    a.tied = std::move(sc.tied);
    a.missing = std::move(sc.missing);
    sig.agents.push_back(std::move(a));
  }
  return sig;
}

}  // namespace iinv::calc
