#include "design/team_problem.hpp"

#include <algorithm>

#include "calculus/channels.hpp"
#include "calculus/signature.hpp"

namespace iinv::design {

std::uint64_t TeamProblem::robot_cost(const Team& t) const {
  std::uint64_t sum = 0;
  for (std::size_t r = 0; r < types.size(); ++r) sum += t[r] * types[r].cost;
  return sum;
}

std::uint64_t TeamProblem::bodies(const Team& t) {
  std::uint64_t sum = 0;
  for (std::uint64_t n : t) sum += n;
  return sum;
}

namespace {

calc::Agent body_agent(const TeamProblem& p, std::size_t r, std::uint64_t count,
                       const calc::ResourceCounts& inventory) {
  calc::Agent a;
  a.name = p.types[r].robot + "-body";
  a.count = count;
  a.is_array = count > 1;
  a.robot = p.types[r].robot;
  a.inventory = inventory;
  a.program.op = calc::Program::Op::skill;
  a.program.skill = p.types[r].body_skill;
  return a;
}

}  // namespace

TeamProblemOrError make_team_problem(const elab::Model& model, const elab::Catalogue& catalogue,
                                     const calc::Protocol& task, std::optional<std::uint64_t> max_bodies) {
  TeamProblemOrError out;
  TeamProblem p;
  p.resources = &model.resources;
  p.weighted = model.resources;
  p.skills = model.skills;
  p.task = task;
  calc::Protocol nothing;
  nothing.name = "(no team)";
  const calc::Signature empty = calc::signature(model.resources, model.skills, nothing);
  p.base = calc::make_covering_problem(model.resources, model.skills, task, empty);
  if (p.base.covers_capped) {
    out.error = "a demand of '" + task.name + "' has more minimal covers than the search takes (4096)";
    return out;
  }
  std::uint64_t demand_units = 0;
  for (const calc::DemandGroup& g : p.base.groups) {
    for (const auto& [id, n] : g.demand.units) demand_units += n * g.count;
  }
  for (const calc::Agent& a : task.agents) p.min_bodies += a.count;
  // A least team never needs more bodies than one per agent, or one per unit of demand: a body none of
  // whose instances is used can be left out at no extra cost (docs/design.md).
  p.max_bodies = max_bodies.value_or(std::max(p.min_bodies, demand_units));
  p.task_bits = calc::match_channels(task.channels, {}).unmatched_bits;
  ChannelPlans plans = channel_plans(task.channels, catalogue.channels);
  if (!plans.error.empty()) {
    out.error = plans.error;
    return out;
  }
  p.plans = std::move(plans.plans);

  std::map<calc::ResourceId, std::uint64_t> part_cost;
  std::uint64_t dearest_part = 0;
  for (const elab::CataloguePart& part : catalogue.parts) {
    part_cost[part.resource] = part.cost;
    dearest_part = std::max(dearest_part, part.cost);
  }
  std::uint64_t robots_at_most = 0;
  for (const elab::CatalogueRobot& cr : catalogue.robots) {
    const elab::Robot& robot = model.robots.at(cr.robot);
    RobotType t;
    t.robot = cr.robot;
    t.cost = cr.cost;
    t.limit = std::min(cr.limit.value_or(p.max_bodies), p.max_bodies);
    calc::Skill body;
    body.name = "(body of " + cr.robot + ")";
    body.uses = robot.inventory;
    t.body_skill = p.skills.add(std::move(body));
    p.types.push_back(std::move(t));
    robots_at_most += cr.cost * p.types.back().limit;
    // The body's supply is computed the way the kernel will compute it from the team protocol.
    calc::Protocol one;
    one.name = "(one " + cr.robot + ")";
    one.agents.push_back(body_agent(p, p.types.size() - 1, 1, robot.inventory));
    const calc::Signature sig = calc::signature(model.resources, p.skills, one);
    p.types.back().supply = calc::without_mechanics(model.resources, sig.agents.front().cover);
  }
  if (p.types.empty()) {
    out.error = "catalogue '" + catalogue.name + "' offers no robot";
    return out;
  }
  p.no_team_cost = 1 + robots_at_most + demand_units * dearest_part;
  for (calc::ResourceId id = 0; id < p.weighted.size(); ++id) {
    auto it = part_cost.find(id);
    p.weighted.at(id).cost = it != part_cost.end() ? it->second : p.no_team_cost;
  }
  out.problem = std::move(p);
  return out;
}

calc::Protocol team_protocol(const TeamProblem& p, const Team& team, const std::vector<calc::Channel>& channels) {
  calc::Protocol out;
  out.name = "team(" + team_name(p, team) + ")";
  for (std::size_t r = 0; r < p.types.size(); ++r) {
    if (team[r] == 0) continue;
    out.agents.push_back(body_agent(p, r, team[r], p.skills[p.types[r].body_skill].uses));
  }
  // Endpoints take no part in a reduction (§3.4): a bought channel is written from and to the first body.
  for (calc::Channel c : channels) {
    if (!out.agents.empty()) {
      c.from = out.agents.front().name;
      c.to = {out.agents.front().name};
    }
    out.channels.push_back(std::move(c));
  }
  return out;
}

std::string team_name(const TeamProblem& p, const Team& team) {
  std::string out;
  for (std::size_t r = 0; r < p.types.size(); ++r) {
    if (team[r] == 0) continue;
    if (!out.empty()) out += " + ";
    if (team[r] > 1) out += std::to_string(team[r]) + " x ";
    out += p.types[r].robot;
  }
  return out.empty() ? "no robot" : out;
}

calc::CoveringProblem problem_with_team(const TeamProblem& p, const Team& team) {
  calc::CoveringProblem out = p.base;
  for (std::size_t r = 0; r < p.types.size(); ++r) {
    for (const auto& [id, n] : p.types[r].supply) {
      if (team[r] > 0) out.available[calc::on_body][id] += n * team[r];
    }
  }
  return out;
}

}  // namespace iinv::design
