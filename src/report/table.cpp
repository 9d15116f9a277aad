#include "report/table.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "codec/certificate_json.hpp"

namespace iinv::report {

namespace {

std::string of_kind(const calc::ResourceTable& r, const calc::ResourceCounts& pool, calc::Kind k) {
  calc::ResourceCounts part;
  for (const auto& [id, n] : pool) {
    if (r[id].kind == k) part[id] = n;
  }
  const std::string s = calc::format_counts(r, part);
  return s.empty() ? "-" : s;
}

bool same_program(const calc::Program& a, const calc::Program& b) {
  if (a.op != b.op || a.skill != b.skill || a.label != b.label || a.children.size() != b.children.size()) return false;
  if (a.condition.any_of_all.size() != b.condition.any_of_all.size()) return false;
  for (std::size_t i = 0; i < a.condition.any_of_all.size(); ++i) {
    const auto& x = a.condition.any_of_all[i];
    const auto& y = b.condition.any_of_all[i];
    if (x.size() != y.size()) return false;
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (x[j].negated != y[j].negated || x[j].skill != y[j].skill) return false;
    }
  }
  for (std::size_t i = 0; i < a.children.size(); ++i) {
    if (!same_program(a.children[i], b.children[i])) return false;
  }
  return true;
}

}  // namespace

ProtocolSummary summarize(const calc::ResourceTable& r, const calc::SkillTable&, const calc::Signature& sig) {
  ProtocolSummary s;
  const calc::Protocol& p = *sig.protocol;
  s.name = p.name;
  for (const calc::Agent& a : p.agents) s.agents += a.count;
  // SPMD: every body runs the same program (an array, or agents with one program).
  const bool same = std::all_of(p.agents.begin(), p.agents.end(), [&](const calc::Agent& a) {
    return same_program(a.program, p.agents.front().program);
  });
  s.programs = s.agents <= 1 ? "single" : same ? "SPMD" : "MPMD";
  calc::ResourceCounts pool = sig.pool();
  for (const auto& [id, n] : p.offboard) pool[id] += n;
  s.effectors = of_kind(r, pool, calc::Kind::effector);
  s.sensors = of_kind(r, pool, calc::Kind::sensor);
  s.computation = of_kind(r, pool, calc::Kind::computation);
  s.communication = of_kind(r, pool, calc::Kind::communication);
  s.clocks = of_kind(r, pool, calc::Kind::clock);
  s.state = of_kind(r, pool, calc::Kind::state);
  s.state_bits = sig.state_bits(r);
  std::set<calc::ResourceId> mechanics;
  for (const calc::AgentSignature& a : sig.agents)
    mechanics.insert(a.demand.mechanics.begin(), a.demand.mechanics.end());
  calc::ResourceCounts m;
  for (calc::ResourceId id : mechanics) m[id] = 1;
  s.mechanics = m.empty() ? "-" : calc::format_counts(r, m);
  s.channels = sig.channel_count();
  s.bits_per_round = sig.bits_per_round();
  s.couplings = p.couplings.size();
  return s;
}

std::string table_text(const std::vector<ProtocolSummary>& columns) {
  std::vector<std::pair<std::string, std::vector<std::string>>> rows = {
      {"", {}},         {"agents", {}},         {"programs", {}},    {"effectors", {}},       {"sensors", {}},
      {"state", {}},    {"state bits", {}},     {"computation", {}}, {"clocks", {}},          {"communication", {}},
      {"channels", {}}, {"bits per round", {}}, {"couplings", {}},   {"mechanics (free)", {}}};
  for (const ProtocolSummary& c : columns) {
    const std::vector<std::string> cells = {c.name,
                                            std::to_string(c.agents),
                                            c.programs,
                                            c.effectors,
                                            c.sensors,
                                            c.state,
                                            std::to_string(c.state_bits),
                                            c.computation,
                                            c.clocks,
                                            c.communication,
                                            std::to_string(c.channels),
                                            std::to_string(c.bits_per_round),
                                            std::to_string(c.couplings),
                                            c.mechanics};
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].second.push_back(cells[i]);
  }
  std::size_t label_width = 0;
  for (const auto& row : rows) label_width = std::max(label_width, row.first.size());
  std::vector<std::size_t> widths(columns.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t j = 0; j < row.second.size(); ++j) widths[j] = std::max(widths[j], row.second[j].size());
  }
  std::string out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string line = fmt::format("{:<{}}", rows[i].first, label_width);
    for (std::size_t j = 0; j < columns.size(); ++j) line += fmt::format(" | {:<{}}", rows[i].second[j], widths[j]);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (i == 0) {
      std::string rule(label_width, '-');
      for (std::size_t w : widths) rule += "-+-" + std::string(w, '-');
      out += rule + "\n";
    }
  }
  return out;
}

nlohmann::json table_json(const std::vector<ProtocolSummary>& columns) {
  nlohmann::json cols = nlohmann::json::array();
  for (const ProtocolSummary& c : columns) {
    cols.push_back({{"protocol", c.name},
                    {"agents", c.agents},
                    {"programs", c.programs},
                    {"effectors", c.effectors},
                    {"sensors", c.sensors},
                    {"state", c.state},
                    {"state_bits", c.state_bits},
                    {"computation", c.computation},
                    {"clocks", c.clocks},
                    {"communication", c.communication},
                    {"channels", c.channels},
                    {"bits_per_round", c.bits_per_round},
                    {"couplings", c.couplings},
                    {"mechanics", c.mechanics}});
  }
  return {{"format", "iinv-table"}, {"version", 1}, {"protocols", std::move(cols)}};
}

std::string signature_text(const calc::ResourceTable& r, const calc::SkillTable& skills, const calc::Signature& sig) {
  const calc::Protocol& p = *sig.protocol;
  std::string out = fmt::format("signature of {}{}\n", p.name, p.is_skill ? " (a skill, as a one-agent protocol)" : "");
  for (const calc::AgentSignature& a : sig.agents) {
    const std::string who = a.agent->is_array ? fmt::format("{}[{}]", a.agent->name, a.agent->count) : a.agent->name;
    out += fmt::format("  {} on {} runs {}\n", who, a.agent->robot, calc::format_program(skills, a.agent->program));
    out += fmt::format("    demand  {}\n", calc::format_demand(r, a.demand));
    out += fmt::format("    uses    {{{}}}{}\n", calc::format_counts(r, a.cover),
                       a.agent->count > 1 ? fmt::format(" on each of {} bodies", a.agent->count) : "");
    calc::ResourceCounts unused = a.agent->inventory;
    for (const auto& [id, n] : a.cover) {
      if ((unused[id] -= std::min(unused[id], n)) == 0) unused.erase(id);
    }
    for (calc::ResourceId m : a.demand.mechanics) unused.erase(m);
    if (!unused.empty()) out += fmt::format("    unused  {{{}}}\n", calc::format_counts(r, unused));
    for (const calc::Cover& t : a.tied)
      out += fmt::format("    ties with {{{}}} (same cost and count)\n", calc::format_counts(r, t));
  }
  if (!p.offboard.empty()) out += fmt::format("  off-board {{{}}}\n", calc::format_counts(r, p.offboard));
  for (const calc::Channel& c : p.channels) {
    out += fmt::format("  {} {} -> {} : {} bits{}\n", c.kind == calc::Channel::Kind::link ? "link" : "broadcast",
                       c.from, fmt::join(c.to, ", "), c.bits,
                       c.multiplicity > 1 ? fmt::format(" x {} channels", c.multiplicity) : "");
  }
  for (const calc::Coupling& c : p.couplings)
    out += fmt::format("  couple {} through {}\n", fmt::join(c.agents, ", "), c.object);
  out += fmt::format("  total: {{{}}}, {} channel(s), {} bits per round, {} state bits\n",
                     calc::format_counts(r, sig.pool()), sig.channel_count(), sig.bits_per_round(), sig.state_bits(r));
  return out;
}

nlohmann::json signature_json(const calc::ResourceTable& r, const calc::SkillTable& skills,
                              const calc::Signature& sig) {
  nlohmann::json agents = nlohmann::json::array();
  for (const calc::AgentSignature& a : sig.agents) {
    agents.push_back({{"agent", a.agent->name},
                      {"count", a.agent->count},
                      {"robot", a.agent->robot},
                      {"program", calc::format_program(skills, a.agent->program)},
                      {"demand", codec::counts_to_json(r, a.demand.units)},
                      {"uses", codec::counts_to_json(r, a.cover)}});
  }
  return {{"format", "iinv-signature"},
          {"version", 1},
          {"protocol", sig.protocol->name},
          {"agents", std::move(agents)},
          {"offboard", codec::counts_to_json(r, sig.protocol->offboard)},
          {"channels", sig.channel_count()},
          {"bits_per_round", sig.bits_per_round()},
          {"state_bits", sig.state_bits(r)},
          {"total", codec::counts_to_json(r, sig.pool())}};
}

}  // namespace iinv::report
