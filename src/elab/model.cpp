#include "elab/model.hpp"

#include "calculus/demand.hpp"

namespace iinv::elab {

const calc::Protocol* Model::protocol(const std::string& name) const {
  auto it = protocol_index.find(name);
  return it == protocol_index.end() ? nullptr : &protocols[it->second];
}

std::optional<calc::Protocol> Model::side(const std::string& name) const {
  if (const calc::Protocol* p = protocol(name)) return *p;
  auto id = skills.find(name);
  if (!id) return std::nullopt;
  const calc::Demand d = calc::skill_demand(resources, skills, *id);
  calc::Protocol p;
  p.name = name;
  p.is_skill = true;
  calc::Agent a;
  a.name = name;
  a.robot = "(its demand)";
  a.inventory = d.units;
  for (calc::ResourceId m : d.mechanics) a.inventory[m] = 1;
  a.program.op = calc::Program::Op::skill;
  a.program.skill = *id;
  p.agents.push_back(std::move(a));
  return p;
}

bool Model::has_side(const std::string& name) const {
  return protocol(name) != nullptr || skills.find(name).has_value();
}

const Part* Model::part(const std::string& name) const {
  for (const Part& p : parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Scenario* Model::scenario(const std::string& name) const {
  for (const Scenario& s : scenarios) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace iinv::elab
