#include "lsp/hover.hpp"

#include <sstream>

#include <fmt/format.h>

#include "calculus/demand.hpp"
#include "calculus/signature.hpp"
#include "report/table.hpp"

namespace iinv::lsp {

namespace {

std::string fenced(const std::string& text) { return "```text\n" + text + (text.ends_with('\n') ? "" : "\n") + "```"; }

std::string names(const calc::ResourceTable& r, const std::vector<calc::ResourceId>& ids) {
  std::vector<std::string> out;
  for (calc::ResourceId id : ids) out.push_back(r[id].name);
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string resource_hover(const elab::Model& m, calc::ResourceId id) {
  const calc::ResourceTable& r = m.resources;
  const calc::Resource& res = r[id];
  std::string out = fmt::format("**resource {}** : {}", res.name, calc::kind_name(res.kind));
  if (res.kind == calc::Kind::mechanics) {
    out += " (geometry: free, never counted)";
  } else {
    out += fmt::format(", {}, cost {}", res.exclusive ? "exclusive" : "shared", res.cost);
  }
  if (res.bits > 0) out += fmt::format(", {} bits", res.bits);
  out += "\n\n";
  if (!res.provides.empty()) out += "provides " + names(r, res.provides) + "\n\n";
  // The reflexive-transitive closure: every demand one instance of it serves.
  std::vector<calc::ResourceId> serves;
  for (calc::ResourceId d = 0; d < r.size(); ++d) {
    if (d != id && r.serves(id, d)) serves.push_back(static_cast<calc::ResourceId>(d));
  }
  if (!serves.empty() && serves.size() != res.provides.size())
    out += "serves (transitively) " + names(r, serves) + "\n\n";
  std::vector<calc::ResourceId> servers;
  for (calc::ResourceId s : r.servers_of(id)) {
    if (s != id) servers.push_back(s);
  }
  if (!servers.empty()) out += "also served by " + names(r, servers) + "\n\n";
  if (res.realizes) out += "realizes skill " + m.skills[*res.realizes].name + "\n\n";
  return out;
}

std::string demand_trace(const calc::ResourceTable& r, const std::vector<calc::DemandStep>& steps) {
  std::string out;
  for (const calc::DemandStep& s : calc::top_down(steps)) {
    out += fmt::format("{}D({}) = {}{}\n", std::string(2 * static_cast<std::size_t>(s.depth), ' '), s.expression,
                       calc::format_demand(r, s.demand), s.law.empty() ? "" : "   by " + s.law);
  }
  return out;
}

std::string skill_hover(const elab::Model& m, calc::SkillId id) {
  const calc::Skill& s = m.skills[id];
  std::string out = fmt::format("**skill {}{}**", s.name, s.parameter.empty() ? "" : "(" + s.parameter + ")");
  if (s.composite) {
    out += " = `" + calc::format_program(m.skills, s.body) + "`\n\n";
  } else {
    out += " uses " + calc::format_counts(m.resources, s.uses) + "\n\n";
  }
  calc::Program p;
  p.op = calc::Program::Op::skill;
  p.skill = id;
  std::vector<calc::DemandStep> trace;
  const calc::Demand d = calc::peak_demand(m.resources, m.skills, p, {}, &trace);
  out += "peak demand D(" + s.name + ") = " + calc::format_demand(m.resources, d) + "\n\n";
  if (trace.size() > 1 || (trace.size() == 1 && !trace.front().law.empty()))
    out += fenced(demand_trace(m.resources, trace));
  return out;
}

std::string protocol_hover(const elab::Model& m, const calc::Protocol& p) {
  const calc::Signature sig = calc::signature(m.resources, m.skills, p);
  std::string out = "**protocol " + p.name + "**\n\n" + fenced(report::signature_text(m.resources, m.skills, sig));
  out += "\n\n" + fenced(report::table_text({report::summarize(m.resources, m.skills, sig)}));
  return out;
}

std::string agent_hover(const elab::Model& m, const std::string& protocol, const std::string& agent) {
  const calc::Protocol* p = m.protocol(protocol);
  if (!p) return "**agent " + agent + "** of protocol " + protocol;
  const calc::Signature sig = calc::signature(m.resources, m.skills, *p);
  for (const calc::AgentSignature& a : sig.agents) {
    if (a.agent->name != agent) continue;
    std::string out =
        fmt::format("**agent {}{}** of protocol {}, on robot {}\n\n", agent,
                    a.agent->is_array ? fmt::format("[{}]", a.agent->count) : "", protocol, a.agent->robot);
    out +=
        fenced(fmt::format("runs    {}\ndemand  {}\nuses    {{{}}}{}", calc::format_program(m.skills, a.agent->program),
                           calc::format_demand(m.resources, a.demand), calc::format_counts(m.resources, a.cover),
                           a.missing.empty() ? "" : "\nmissing " + names(m.resources, a.missing)));
    return out;
  }
  return "**agent " + agent + "** of protocol " + protocol;
}

// `**catalogue lab**: ...` then one line per kind of entry, with prices and limits as declared.
std::string catalogue_hover(const elab::Model& m, const elab::Catalogue& c) {
  auto limit = [](const std::optional<std::uint64_t>& l) { return l ? fmt::format(" (limit {})", *l) : ""; };
  std::string robots, parts, channels;
  for (const elab::CatalogueRobot& r : c.robots)
    robots += fmt::format("{}{} at {}{}", robots.empty() ? "" : ", ", r.robot, r.cost, limit(r.limit));
  for (const elab::CataloguePart& p : c.parts)
    parts += fmt::format("{}{} at {}", parts.empty() ? "" : ", ", m.resources[p.resource].name, p.cost);
  for (const elab::CatalogueChannel& ch : c.channels) {
    channels += fmt::format("{}{} of {} bit{} at {}{}", channels.empty() ? "" : ", ",
                            ch.kind == calc::Channel::Kind::link ? "link" : "broadcast", ch.bits,
                            ch.bits == 1 ? "" : "s", ch.cost, limit(ch.limit));
  }
  std::string out = fmt::format("**catalogue {}**: robot types and parts for `iinv design`", c.name);
  if (!robots.empty()) out += "\n\nrobots: " + robots;
  if (!parts.empty()) out += "\n\nparts: " + parts;
  if (!channels.empty()) out += "\n\nchannels: " + channels;
  return out;
}

}  // namespace

std::optional<std::string> hover_name(const Analysis& a, const Occurrence& def) {
  const elab::Model& m = a.program.model;
  const std::string name(def.name);  // the model looks names up as strings
  if (!def.kind) return std::nullopt;
  switch (*def.kind) {
    case SymbolKind::resource:
      if (auto id = m.resources.find(name)) return resource_hover(m, *id);
      break;
    case SymbolKind::skill:
      if (auto id = m.skills.find(name)) return skill_hover(m, *id);
      break;
    case SymbolKind::robot:
      if (auto it = m.robots.find(name); it != m.robots.end()) {
        return fmt::format("**robot {}** has {}\n\ncost {} ({} instances)", name,
                           calc::format_counts(m.resources, it->second.inventory),
                           calc::total_cost(m.resources, calc::without_mechanics(m.resources, it->second.inventory)),
                           calc::total_count(it->second.inventory));
      }
      break;
    case SymbolKind::protocol:
      if (const calc::Protocol* p = m.protocol(name)) return protocol_hover(m, *p);
      break;
    case SymbolKind::agent: return agent_hover(m, std::string(def.scope), name);
    case SymbolKind::part:
      if (const elab::Part* p = m.part(name))
        return fmt::format("**part {}**: a polygon of {} vertices", name, p->polygon.size());
      break;
    case SymbolKind::scenario:
      if (const elab::Scenario* s = m.scenario(name))
        return fmt::format("**scenario {}**: {} entries", name, s->settings.size());
      break;
    case SymbolKind::catalogue:
      if (auto it = m.catalogues.find(name); it != m.catalogues.end()) return catalogue_hover(m, it->second);
      break;
  }
  // Declared but not elaborated (a syntax or meaning error of its own, reported there).
  return fmt::format("**{} {}** (not elaborated: see its diagnostics)", symbol_kind_name(*def.kind), name);
}

std::string hover_claim(const ClaimSite& claim, const ClaimVerdict* verdict) {
  std::string out = "**" + claim.text + "**\n\n";
  if (!verdict) return out + "being checked...";
  out += verdict->summary + "\n\n";
  if (verdict->proof.empty()) return out;
  std::istringstream in(verdict->proof);
  std::string line, head;
  std::size_t n = 0;
  while (std::getline(in, line) && n < hover_proof_lines) {
    head += line + "\n";
    ++n;
  }
  if (std::getline(in, line)) head += "...\n";
  return out + fenced(head);
}

}  // namespace iinv::lsp
