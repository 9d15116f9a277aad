// Pass 5: protocols — agents and their demands, off-board resources, channels, couplings, re-bindings.
#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "calculus/signature.hpp"
#include "diag/edit_distance.hpp"
#include "elab/passes.hpp"

namespace iinv::elab {

namespace {

// The Context::incomplete key of an agent whose program is incomplete: `/` cannot occur in a name.
std::string agent_key(const std::string& protocol, const std::string& agent) { return protocol + "/" + agent; }

// The agents of a protocol (or re-binding) whose items the parser dropped. Looked up without inserting:
// most protocols have none, and an empty set per protocol is a wide spec's megabytes.
const std::set<std::string>& broken_agents_of(const Context& ctx, const std::string& protocol) {
  static const std::set<std::string> none;
  const auto it = ctx.broken_agents.find(protocol);
  return it == ctx.broken_agents.end() ? none : it->second;
}

struct AgentInfo {
  std::size_t index;
  diag::Span span;
};

class ProtocolBuilder {
 public:
  ProtocolBuilder(Context& ctx, const ast::ProtocolDecl& decl) : ctx_(ctx), decl_(decl) {}

  calc::Protocol build() {
    protocol_.name = decl_.name.text;
    const PassedOverWatch watch(ctx_);
    if (!decl_.broken_agents.empty()) {
      std::set<std::string>& broken = ctx_.broken_agents[decl_.name.text];
      for (const ast::Name& n : decl_.broken_agents) broken.insert(n.text);
    }
    std::size_t agent_names = 0;
    for (const ast::ProtocolItem& item : decl_.items) {
      if (const auto* a = std::get_if<ast::AgentItem>(&item)) agent_names += a->names.size();
    }
    protocol_.agents.reserve(agent_names);
    for (const ast::ProtocolItem& item : decl_.items) {
      if (const auto* a = std::get_if<ast::AgentItem>(&item)) add_agents(*a);
    }
    report_shortfalls();
    for (const ast::ProtocolItem& item : decl_.items) {
      std::visit([&](const auto& i) { add_item(i); }, item);
    }
    if (watch.saw_passed_over() || !decl_.broken_agents.empty()) ctx_.incomplete.insert(decl_.name.text);
    return std::move(protocol_);
  }

 private:
  void add_item(const ast::AgentItem&) {}

  void add_agents(const ast::AgentItem& item) {
    auto robot = ctx_.model.robots.find(item.robot.text);
    if (robot == ctx_.model.robots.end()) unknown_name(ctx_, item.robot, DeclKind::robot, "E0511");
    const PassedOverWatch watch(ctx_);
    const calc::Program program = lower_program(ctx_, item.program);
    // A broken skill leaves the demand only partly known, a broken resource the robot's inventory:
    // checking one against the other would report follow-on errors, so these agents are not checked.
    const bool program_whole = !watch.saw_passed_over();
    const bool whole = program_whole && !is_incomplete(ctx_, item.robot.text);
    for (const ast::AgentName& n : item.names) {
      if (auto prev = agents_.find(n.name.text); prev != agents_.end()) {
        diag::Diagnostic& d = ctx_.diags.error(
            n.name.span, "E0512",
            fmt::format("agent '{}' is declared twice in protocol '{}'", n.name.text, decl_.name.text));
        d.notes.push_back({prev->second.span, "first declared here"});
        continue;
      }
      if (n.array_size && *n.array_size == 0) {
        ctx_.diags.error(n.span, "E0513", "an array has at least one element");
        continue;
      }
      calc::Agent agent;
      agent.name = n.name.text;
      agent.count = n.array_size.value_or(1);
      agent.is_array = n.array_size.has_value();
      agent.robot = item.robot.text;
      if (robot != ctx_.model.robots.end()) agent.inventory = robot->second.inventory;
      agent.program = program;
      agents_.emplace(agent.name, AgentInfo{protocol_.agents.size(), n.name.span});
      if (!program_whole) ctx_.incomplete.insert(agent_key(decl_.name.text, agent.name));
      protocol_.agents.push_back(std::move(agent));
      if (robot != ctx_.model.robots.end() && whole) check_demand(protocol_.agents.back(), n.name.span);
    }
  }

  void check_demand(const calc::Agent& agent, diag::Span span) {
    const calc::ResourceTable& r = ctx_.model.resources;
    const calc::Demand d = calc::peak_demand(r, ctx_.model.skills, agent.program, agent.inventory);
    const calc::SignatureCover& cover = ctx_.covers->signature_cover(d, agent.inventory);
    for (calc::ResourceId missing : cover.missing) {
      const std::uint64_t need = d.units.at(missing);
      const auto have_it = agent.inventory.find(missing);
      const std::uint64_t have = have_it == agent.inventory.end() ? 0 : have_it->second;
      std::string what =
          r[missing].exclusive && have > 0
              ? fmt::format("{} x {} at once but robot '{}' has {}", need, r[missing].name, agent.robot, have)
              : fmt::format("'{}' but robot '{}' has nothing that serves it", r[missing].name, agent.robot);
      Shortfall& s = shortfalls_[{agent.robot, what}];
      if (s.agents.empty()) {
        s.span = span;
        s.help =
            fmt::format("add '{}' to robot '{}', or run a program that does not need it", r[missing].name, agent.robot);
      }
      s.agents.push_back(agent.name);
    }
    if (cover.cover && !cover.proved) {
      ctx_.diags
          .warning(span, "W0517",
                   fmt::format("agent '{}': the least cover of its demand was not proved in {} search nodes; "
                               "the signature takes the best found, {{{}}}",
                               agent.name, calc::signature_search_cap, calc::format_counts(r, *cover.cover)))
          .help = "give the robot fewer interchangeable resources, or fewer `provides` among them";
    }
    if (cover.cover && !cover.tied.empty()) {
      std::string others;
      for (const calc::Cover& c : cover.tied) others += (others.empty() ? "" : "; ") + calc::format_counts(r, c);
      ctx_.diags.warning(span, "W0515",
                         fmt::format("agent '{}': covers tie on cost and count; the signature takes {{{}}} over {{{}}}",
                                     agent.name, calc::format_counts(r, *cover.cover), others));
    }
  }

  const AgentInfo* endpoint(const ast::Name& n) {
    auto it = agents_.find(n.text);
    if (it != agents_.end()) return &it->second;
    if (broken_agents_of(ctx_, decl_.name.text).count(n.text) > 0) {
      note_passed_over(ctx_);  // its agent item had a syntax error, reported there
      return nullptr;
    }
    diag::Diagnostic& d =
        ctx_.diags.error(n.span, "E0521", fmt::format("unknown agent '{}' in protocol '{}'", n.text, decl_.name.text));
    std::vector<std::string> names;
    for (const auto& [name, info] : agents_) names.push_back(name);
    for (const std::string& name : broken_agents_of(ctx_, decl_.name.text)) names.push_back(name);
    if (auto s = diag::closest_name(n.text, names)) d.message += fmt::format("; did you mean '{}'?", *s);
    d.help = "channels and couplings connect agents declared in the same protocol";
    return nullptr;
  }

  std::uint64_t bits_of(const std::optional<std::uint64_t>& bits, diag::Span span) {
    if (!bits) {
      ctx_.diags.warning(span, "W0522", "channel without 'bits': it carries 0 bits").help =
          "write `: LABEL bits N;` with the size of one message";
    }
    return bits.value_or(0);
  }

  void add_item(const ast::UsesItem& item) {
    for (const ast::CountedName& u : item.resources) {
      auto id = ctx_.model.resources.find(u.name.text);
      if (!id) {
        unknown_name(ctx_, u.name, DeclKind::resource, "E0516");
        continue;
      }
      protocol_.offboard[*id] += u.count;
    }
  }

  void add_item(const ast::LinkItem& item) {
    const std::uint64_t bits = bits_of(item.bits, item.span);
    for (const ast::LinkSegment& seg : item.segments) {
      const AgentInfo* from = endpoint(seg.from);
      for (const ast::Name& to_name : seg.to) {
        const AgentInfo* to = endpoint(to_name);
        if (!from || !to) continue;
        const calc::Agent& a = protocol_.agents[from->index];
        const calc::Agent& b = protocol_.agents[to->index];
        if (a.is_array && b.is_array) {
          ctx_.diags
              .error(to_name.span, "E0523",
                     fmt::format("a link between two arrays ('{}' and '{}') is not supported in this version", a.name,
                                 b.name))
              .help = "link each array to an agent that relays, or use a broadcast";
          continue;
        }
        // One channel per pair: an agent and an n-element array are n channels, each way.
        const std::uint64_t n = a.is_array ? a.count : b.is_array ? b.count : 1;
        calc::Channel ch{calc::Channel::Kind::link, bits,   n * (seg.both_ways ? 2 : 1),
                         item.label.text,           a.name, {b.name}};
        protocol_.channels.push_back(std::move(ch));
      }
    }
  }

  void add_item(const ast::BroadcastItem& item) {
    const std::uint64_t bits = bits_of(item.bits, item.span);
    const AgentInfo* from = endpoint(item.from);
    std::vector<std::string> targets;
    for (const ast::Name& t : item.to) {
      if (endpoint(t)) targets.push_back(t.text);
    }
    if (!from) return;
    protocol_.channels.push_back({calc::Channel::Kind::broadcast, bits, 1, item.label.text, item.from.text, targets});
  }

  void add_item(const ast::CoupleItem& item) {
    calc::Coupling c;
    for (const ast::Name& a : item.agents) {
      if (endpoint(a)) c.agents.push_back(a.text);
    }
    c.object = item.object.text;
    protocol_.couplings.push_back(std::move(c));
  }

  // One E0514 per robot and shortfall, at the first agent, naming every agent that has it: forty agents
  // on one robot short of a sensor are one problem, not forty.
  void report_shortfalls() {
    // Diagnostics are sorted by position when printed, so the map's order does not show.
    for (const auto& [key, s] : shortfalls_) {
      std::string who = fmt::format("agent '{}'", s.agents.front());
      if (s.agents.size() > 1) {
        constexpr std::size_t shown = 4;
        who = "agents ";
        for (std::size_t i = 0; i < s.agents.size() && i < shown; ++i) who += (i ? ", '" : "'") + s.agents[i] + "'";
        if (s.agents.size() > shown) who += fmt::format(" and {} more", s.agents.size() - shown);
      }
      ctx_.diags.error(s.span, "E0514", fmt::format("{} need{} {}", who, s.agents.size() > 1 ? "" : "s", key.second))
          .help = s.help;
    }
  }

  struct Shortfall {
    diag::Span span;
    std::string help;
    std::vector<std::string> agents;
  };

  Context& ctx_;
  const ast::ProtocolDecl& decl_;
  calc::Protocol protocol_;
  std::map<std::string, AgentInfo> agents_;
  std::map<std::pair<std::string, std::string>, Shortfall> shortfalls_;  // (robot, what is missing)
};

// No pass after this one reads a protocol's items, and with Context::release_items the tree is a mutable
// object (elab/loader.cpp) that this program alone holds: its const view may be written through.
void release_items(const ast::ProtocolDecl& d) {
  std::vector<ast::ProtocolItem>().swap(const_cast<ast::ProtocolDecl&>(d).items);
}

void add_protocol(Context& ctx, calc::Protocol p, diag::Span span) {
  ctx.model.protocol_index[p.name] = ctx.model.protocols.size();
  ctx.model.protocol_spans[p.name] = span;
  ctx.model.protocols.push_back(std::move(p));
}

void rebind(Context& ctx, const ast::ProtocolAlias& alias) {
  const calc::Protocol* base = ctx.model.protocol(alias.base.text);
  if (!base) {
    unknown_name(ctx, alias.base, DeclKind::protocol, "E0531");
    return;
  }
  calc::Protocol p = *base;
  p.name = alias.name.text;
  const PassedOverWatch watch(ctx);
  const std::set<std::string> broken = broken_agents_of(ctx, alias.base.text);
  if (!broken.empty()) ctx.broken_agents[alias.name.text] = broken;
  for (const calc::Agent& a : p.agents) {  // an agent's program stays as incomplete as in the base
    if (is_incomplete(ctx, agent_key(alias.base.text, a.name))) {
      ctx.incomplete.insert(agent_key(p.name, a.name));
    }
  }
  for (const auto& rebinding : alias.rebinds) {
    // Named references, not structured bindings: clang 14 cannot capture those in the lambda below.
    const ast::Name& agent_name = rebinding.first;
    const ast::Name& robot_name = rebinding.second;
    auto agent =
        std::find_if(p.agents.begin(), p.agents.end(), [&](const calc::Agent& a) { return a.name == agent_name.text; });
    if (agent == p.agents.end()) {
      if (broken.count(agent_name.text) > 0) {
        note_passed_over(ctx);  // the base's agent item had a syntax error, reported there
        continue;
      }
      ctx.diags.error(agent_name.span, "E0532",
                      fmt::format("protocol '{}' has no agent '{}'", alias.base.text, agent_name.text));
      continue;
    }
    auto robot = ctx.model.robots.find(robot_name.text);
    if (robot == ctx.model.robots.end()) {
      unknown_name(ctx, robot_name, DeclKind::robot, "E0533");
      continue;
    }
    agent->robot = robot_name.text;
    agent->inventory = robot->second.inventory;
    // As in a block: a demand or inventory only partly known is not checked.
    if (is_incomplete(ctx, robot_name.text) || is_incomplete(ctx, agent_key(p.name, agent->name))) {
      ctx.incomplete.insert(p.name);
      continue;
    }
    const calc::Demand d = calc::peak_demand(ctx.model.resources, ctx.model.skills, agent->program, agent->inventory);
    const calc::SignatureCover& cover = ctx.covers->signature_cover(d, agent->inventory);
    for (calc::ResourceId missing : cover.missing) {
      ctx.diags.error(robot_name.span, "E0514",
                      fmt::format("agent '{}' on robot '{}' needs '{}', which the robot cannot serve", agent->name,
                                  robot_name.text, ctx.model.resources[missing].name));
    }
  }
  if (watch.saw_passed_over() || is_incomplete(ctx, alias.base.text)) ctx.incomplete.insert(p.name);
  add_protocol(ctx, std::move(p), alias.name.span);
}

}  // namespace

void elaborate_protocols(Context& ctx) {
  ctx.model.protocols.reserve(count_decls<ast::ProtocolDecl>(ctx) + count_decls<ast::ProtocolAlias>(ctx));
  ctx.covers.emplace(ctx.model.resources);  // the table is closed: no pass after the skills changes it
  for_each_decl<ast::ProtocolDecl>(ctx, [&](const ast::ProtocolDecl& d) {
    if (!owns_its_name(ctx, d)) return;
    add_protocol(ctx, ProtocolBuilder(ctx, d).build(), d.name.span);
    if (ctx.release_items) release_items(d);
  });
  // Re-bindings may refer to each other in any order: resolve until no progress.
  std::vector<const ast::ProtocolAlias*> pending;
  for_each_decl<ast::ProtocolAlias>(ctx, [&](const ast::ProtocolAlias& a) {
    if (owns_its_name(ctx, a)) pending.push_back(&a);
  });
  bool progress = true;
  while (!pending.empty() && progress) {
    progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const bool base_known = ctx.model.protocol((*it)->base.text) != nullptr;
      const bool base_is_pending = std::any_of(pending.begin(), pending.end(), [&](const ast::ProtocolAlias* o) {
        return o->name.text == (*it)->base.text;
      });
      if (base_known || !base_is_pending) {
        rebind(ctx, **it);
        it = pending.erase(it);
        progress = true;
      } else {
        ++it;
      }
    }
  }
  for (const ast::ProtocolAlias* a : pending) {
    ctx.diags.error(a->base.span, "E0534", fmt::format("protocol '{}' is defined in terms of itself", a->name.text));
  }
}

}  // namespace iinv::elab
