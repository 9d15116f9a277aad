#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "calculus/signature.hpp"
#include "lint/lint.hpp"

namespace iinv::lint {

namespace {

// Resources that some least cover of the agent's demand takes (ties count: any of them may be the one used),
// and the mechanics the demand relies on: a body part that realizes a skill is what makes the skill need
// nothing else, so it is used though no cover counts it (it costs nothing).
std::set<calc::ResourceId> covered(const calc::AgentSignature& a) {
  std::set<calc::ResourceId> used(a.demand.mechanics.begin(), a.demand.mechanics.end());
  for (const auto& [id, n] : a.cover) used.insert(id);
  for (const calc::Cover& c : a.tied) {
    for (const auto& [id, n] : c) used.insert(id);
  }
  return used;
}

// Where each agent is declared, by protocol and name (an agent that came from a re-binding has none).
std::map<std::pair<std::string_view, std::string_view>, diag::Span> agent_spans(const index::NameUses& names) {
  std::map<std::pair<std::string_view, std::string_view>, diag::Span> spans;
  for (const auto& [name, uses] : names.names()) {
    if (!name.first.empty() && uses.declared_at) spans.emplace(name, *uses.declared_at);
  }
  return spans;
}

}  // namespace

void idle_resources(const index::NameUses& names, diag::FileId root, const elab::Model& model,
                    diag::Diagnostics& diags) {
  const auto agents = agent_spans(names);
  for (const calc::Protocol& p : model.protocols) {
    const auto span = model.protocol_spans.find(p.name);
    if (p.is_skill || span == model.protocol_spans.end() || span->second.file != root) continue;
    const calc::Signature sig = calc::signature(model.resources, model.skills, p);
    for (const calc::AgentSignature& a : sig.agents) {
      if (!a.missing.empty()) continue;  // an unmet demand is an error already
      const std::set<calc::ResourceId> used = covered(a);
      std::vector<std::string> idle;
      for (const auto& [id, n] : a.agent->inventory) {
        if (n > 0 && !used.contains(id)) idle.push_back(model.resources[id].name);
      }
      if (idle.empty()) continue;
      const auto at = agents.find({p.name, a.agent->name});
      diags
          .warning(at == agents.end() ? span->second : at->second, "W0612",
                   fmt::format("agent '{}' of '{}' runs on '{}', whose {} {} never used by its program", a.agent->name,
                               p.name, a.agent->robot, fmt::join(idle, ", "), idle.size() == 1 ? "is" : "are"))
          .help = "a robot without them would serve (cheaper in a design), or silence this with `# iinv: allow(W0612)`";
    }
  }
}

}  // namespace iinv::lint
