#include <stdexcept>

#include "sim/behaviours/behaviour.hpp"

namespace iinv::sim {

std::unique_ptr<Behaviour> BehaviourRegistry::make(const std::string& skill_name, const std::string& label) const {
  auto it = factories_.find(skill_name);
  if (it == factories_.end())
    throw std::out_of_range("skill '" + skill_name + "' has no behaviour in the simulator");
  return it->second(label);
}

std::vector<std::string> BehaviourRegistry::names() const {
  std::vector<std::string> result;
  for (const auto& [name, factory] : factories_) result.push_back(name);
  return result;
}

}  // namespace iinv::sim
