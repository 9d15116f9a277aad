#include <fmt/format.h>

#include "codec/certificate_json.hpp"
#include "design/design_output.hpp"

namespace iinv::design {

using nlohmann::json;

namespace {

json counts_json(const calc::ResourceTable& r, const calc::ResourceCounts& c) { return codec::counts_to_json(r, c); }

std::variant<calc::ResourceCounts, std::string> counts_from_json(const calc::ResourceTable& r, const json& j,
                                                                 const std::string& where) {
  calc::ResourceCounts out;
  if (!j.is_object()) return where + ": expected an object of counts";
  for (const auto& [name, v] : j.items()) {
    const auto id = r.find(name);
    if (!id) return where + ": unknown resource '" + name + "'";
    if (!v.is_number_unsigned()) return where + "/" + name + ": expected a count";
    if (v.get<std::uint64_t>() > 0) out[*id] = v.get<std::uint64_t>();
  }
  return out;
}

json team_json(const TeamProblem& p, const Team& t) {
  json out = json::object();
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t[r] > 0) out[p.types[r].robot] = t[r];
  }
  return out;
}

json bound_node_json(const calc::ResourceTable& r, const calc::BoundNode& n) {
  if (n.leaf) {
    json j = {{"bound", n.bound}};
    if (!n.prices.empty()) j["prices"] = counts_json(r, n.prices);
    return j;
  }
  json children = json::array();
  for (const calc::BoundChild& c : n.children) {
    children.push_back({{"lo", c.range.lo}, {"hi", c.range.hi}, {"node", bound_node_json(r, c.node)}});
  }
  return {{"group", n.group}, {"cover", n.cover}, {"children", children}};
}

std::variant<calc::BoundNode, std::string> bound_node_from_json(const calc::ResourceTable& r, const json& j,
                                                                const std::string& where, int depth) {
  calc::BoundNode n;
  if (!j.is_object() || depth > 10'000) return where + ": expected a tree node";
  if (!j.contains("children")) {
    if (!j.contains("bound") || !j["bound"].is_number_unsigned()) return where + "/bound: expected a count";
    n.bound = j["bound"].get<std::uint64_t>();
    if (j.contains("prices")) {
      auto prices = counts_from_json(r, j["prices"], where + "/prices");
      if (auto* e = std::get_if<std::string>(&prices)) return *e;
      n.prices = std::get<calc::ResourceCounts>(prices);
    }
    return n;
  }
  n.leaf = false;
  if (!j.contains("group") || !j["group"].is_number_unsigned() || !j.contains("cover") ||
      !j["cover"].is_number_unsigned() || !j["children"].is_array()) {
    return where + ": a split needs group, cover and children";
  }
  n.group = j["group"].get<std::size_t>();
  n.cover = j["cover"].get<std::size_t>();
  for (std::size_t i = 0; i < j["children"].size(); ++i) {
    const json& c = j["children"][i];
    const std::string at = fmt::format("{}/children/{}", where, i);
    if (!c.is_object() || !c.contains("lo") || !c["lo"].is_number_unsigned() || !c.contains("hi") ||
        !c["hi"].is_number_unsigned() || !c.contains("node")) {
      return at + ": a child needs lo, hi and node";
    }
    auto child = bound_node_from_json(r, c["node"], at + "/node", depth + 1);
    if (auto* e = std::get_if<std::string>(&child)) return *e;
    n.children.push_back(
        {{c["lo"].get<std::uint64_t>(), c["hi"].get<std::uint64_t>()}, std::move(std::get<calc::BoundNode>(child))});
  }
  return n;
}

const char* kind_text(TeamNode::Kind k) {
  switch (k) {
    case TeamNode::Kind::split: return "split";
    case TeamNode::Kind::priced: return "priced";
    case TeamNode::Kind::fixed: return "fixed";
    case TeamNode::Kind::open: return "open";
  }
  return "open";
}

std::variant<TeamNode, std::string> node_from_json(const TeamProblem& p, const json& j, const std::string& where,
                                                   int depth) {
  TeamNode n;
  if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string() || depth > 10'000) {
    return where + ": expected a team tree node with a kind";
  }
  const std::string kind = j["kind"].get<std::string>();
  if (j.contains("bound")) {
    if (!j["bound"].is_number_unsigned()) return where + "/bound: expected a count";
    n.bound = j["bound"].get<std::uint64_t>();
  }
  if (kind == "priced") {
    n.kind = TeamNode::Kind::priced;
    for (int pool = 0; pool < 2; ++pool) {
      const char* key = pool == calc::on_body ? "prices_on_body" : "prices_off_board";
      if (!j.contains(key)) continue;
      auto prices = counts_from_json(*p.resources, j[key], where + "/" + key);
      if (auto* e = std::get_if<std::string>(&prices)) return *e;
      n.prices[static_cast<std::size_t>(pool)] = std::get<calc::ResourceCounts>(prices);
    }
    return n;
  }
  if (kind == "fixed") {
    n.kind = TeamNode::Kind::fixed;
    if (!j.contains("additions_threshold") || !j["additions_threshold"].is_number_unsigned()) {
      return where + "/additions_threshold: expected a count";
    }
    n.additions_threshold = j["additions_threshold"].get<std::uint64_t>();
    if (j.contains("additions")) {
      auto tree = bound_node_from_json(*p.resources, j["additions"], where + "/additions", 0);
      if (auto* e = std::get_if<std::string>(&tree)) return *e;
      n.additions = std::move(std::get<calc::BoundNode>(tree));
    }
    return n;
  }
  if (kind == "open") {
    n.kind = TeamNode::Kind::open;
    return n;
  }
  if (kind != "split") return where + "/kind: unknown kind '" + kind + "'";
  n.kind = TeamNode::Kind::split;
  if (!j.contains("robot") || !j["robot"].is_string() || !j.contains("children") || !j["children"].is_array()) {
    return where + ": a split needs robot and children";
  }
  const std::string robot = j["robot"].get<std::string>();
  n.type = p.types.size();
  for (std::size_t r = 0; r < p.types.size(); ++r) {
    if (p.types[r].robot == robot) n.type = r;
  }
  if (n.type == p.types.size()) return where + "/robot: '" + robot + "' is not in the catalogue";
  for (std::size_t i = 0; i < j["children"].size(); ++i) {
    const json& c = j["children"][i];
    const std::string at = fmt::format("{}/children/{}", where, i);
    if (!c.is_object() || !c.contains("lo") || !c["lo"].is_number_unsigned() || !c.contains("hi") ||
        !c["hi"].is_number_unsigned() || !c.contains("node")) {
      return at + ": a child needs lo, hi and node";
    }
    auto child = node_from_json(p, c["node"], at + "/node", depth + 1);
    if (auto* e = std::get_if<std::string>(&child)) return *e;
    n.children.push_back(
        {{c["lo"].get<std::uint64_t>(), c["hi"].get<std::uint64_t>()}, std::move(std::get<TeamNode>(child))});
  }
  return n;
}

const char* status_text(LeastTeam::Status s) {
  switch (s) {
    case LeastTeam::Status::found: return "found";
    case LeastTeam::Status::none: return "none";
    case LeastTeam::Status::budget: return "budget";
  }
  return "budget";
}

json serving_json(const prover::ClaimResult& c) {
  return {{"claim", c.claim.text},
          {"verdict", prover::verdict_name(c.verdict)},
          {"kernel", c.kernel.accepted() ? "accepted" : kernel::rejection_name(c.kernel.rejection)}};
}

json channels_json(const ChannelPlan& plan) {
  json out = json::array();
  for (const calc::Channel& c : plan.bought) {
    out.push_back({{"kind", c.kind == calc::Channel::Kind::link ? "link" : "broadcast"},
                   {"bits", c.bits},
                   {"count", c.multiplicity}});
  }
  return out;
}

json ties_json(const elab::Model& model, const DesignResult& r, const FrontPoint& p) {
  json out = json::array();
  for (const TiedPoint& t : p.ties) {
    const TeamProblem& tp = *r.tasks[t.task].problem;
    out.push_back({{"task", r.tasks[t.task].task},
                   {"team", team_json(tp, t.team)},
                   {"additions", counts_json(model.resources, t.additions)},
                   {"channels", channels_json(tp.plans[t.plan])},
                   {"serving", serving_json(t.serving)}});
  }
  return out;
}

}  // namespace

json team_node_json(const TeamProblem& p, const TeamNode& n) {
  json j = {{"kind", kind_text(n.kind)}, {"bound", n.bound}};
  switch (n.kind) {
    case TeamNode::Kind::priced:
      if (!n.prices[calc::on_body].empty()) j["prices_on_body"] = counts_json(*p.resources, n.prices[calc::on_body]);
      if (!n.prices[calc::off_board].empty()) {
        j["prices_off_board"] = counts_json(*p.resources, n.prices[calc::off_board]);
      }
      break;
    case TeamNode::Kind::fixed:
      j["additions_threshold"] = n.additions_threshold;
      if (n.additions_threshold > 0) j["additions"] = bound_node_json(*p.resources, n.additions);
      break;
    case TeamNode::Kind::split: {
      j["robot"] = p.types[n.type].robot;
      json children = json::array();
      for (const TeamChild& c : n.children) {
        children.push_back({{"lo", c.range.lo}, {"hi", c.range.hi}, {"node", team_node_json(p, c.node)}});
      }
      j["children"] = std::move(children);
      break;
    }
    case TeamNode::Kind::open: break;
  }
  return j;
}

std::variant<TeamNode, std::string> team_node_from_json(const TeamProblem& p, const json& j) {
  return node_from_json(p, j, "tree", 0);
}

json team_trees_json(const elab::Model& model, const DesignResult& r) {
  (void)model;
  json tasks = json::array();
  for (const TaskDesign& t : r.tasks) {
    json searches = json::array();
    for (const TaskSolve& s : t.solves) {
      searches.push_back({{"max_bodies", s.least.max_bodies},
                          {"threshold", s.least.threshold},
                          {"tree", team_node_json(*t.problem, s.least.tree)}});
    }
    tasks.push_back({{"task", t.task}, {"searches", std::move(searches)}});
  }
  return {{"format", "iinv-design-certificate"},
          {"version", 1},
          {"design", r.query.text},
          {"catalogue", r.query.catalogue},
          {"tasks", std::move(tasks)}};
}

json design_json(const elab::Model& model, const DesignResult& r) {
  json tasks = json::array();
  for (const TaskDesign& t : r.tasks) {
    json task = {{"task", t.task}};
    if (!t.error.empty()) {
      task["error"] = t.error;
      tasks.push_back(std::move(task));
      continue;
    }
    const TeamProblem& p = *t.problem;
    task["bits"] = p.task_bits;
    task["min_bodies"] = p.min_bodies;
    task["max_bodies"] = p.max_bodies;
    task["excluded_by_bits"] = t.excluded_by_bits;
    json searches = json::array();
    for (const TaskSolve& s : t.solves) {
      json sj = {{"max_bodies", s.least.max_bodies},      {"status", status_text(s.least.status)},
                 {"lower_bound", s.least.lower_bound},    {"team_nodes", s.least.nodes},
                 {"tree_nodes", tree_size(s.least.tree)}, {"tree_checked", s.check_error.empty()}};
      if (!s.least.team.empty() && s.least.cost < p.no_team_cost) {
        sj["cost"] = s.least.cost;
        sj["team"] = team_json(p, s.least.team);
      }
      if (!s.check_error.empty()) sj["check_error"] = s.check_error;
      searches.push_back(std::move(sj));
    }
    task["searches"] = std::move(searches);
    tasks.push_back(std::move(task));
  }
  json front = json::array();
  for (const FrontPoint& p : r.front) {
    const TeamProblem& tp = *r.tasks[p.task].problem;
    json no_cheaper = json::array();
    for (const NoCheaper& nc : p.no_cheaper) {
      const TaskDesign& other = r.tasks[nc.task];
      if (nc.too_few_bodies) {
        no_cheaper.push_back({{"task", other.task}, {"needs_bodies", other.problem->min_bodies}});
      } else {
        const TaskSolve& s = other.solves[nc.solve];
        no_cheaper.push_back({{"task", other.task},
                              {"max_bodies", s.least.max_bodies},
                              {"at_least", s.least.threshold},
                              {"channel_cost", nc.channel_cost},
                              {"checked", s.check_error.empty()}});
      }
    }
    front.push_back({{"task", r.tasks[p.task].task},
                     {"cost", p.cost},
                     {"bits", p.bits},
                     {"bodies", p.bodies},
                     {"team", team_json(tp, p.team)},
                     {"additions", counts_json(model.resources, p.additions)},
                     {"channels", channels_json(tp.plans[p.plan])},
                     {"proved", p.proved},
                     {"lower_bound", p.lower_bound},
                     {"serving", serving_json(p.serving)},
                     {"no_cheaper", std::move(no_cheaper)},
                     {"teams_here", p.teams_here},
                     {"ties_complete", p.ties_complete},
                     {"ties", ties_json(model, r, p)}});
  }
  json j = {
      {"design", r.query.text},    {"catalogue", r.query.catalogue},         {"tasks", std::move(tasks)},
      {"front", std::move(front)}, {"budget_exhausted", r.budget_exhausted}, {"certificates_ok", r.certificates_ok},
      {"nodes", r.nodes}};
  if (r.input_error) j["error"] = r.error;
  if (r.as_written) j["as_written"] = *r.as_written;
  if (!r.verdict_detail.empty()) j["detail"] = r.verdict_detail;
  return j;
}

}  // namespace iinv::design
