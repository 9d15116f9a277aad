// The behaviour registry (a skill name to a factory of its behaviour) and the standard set: every skill of
// the paper that the simulator can run, with the settings they share.
#include <stdexcept>

#include "sim/behaviours/behaviour.hpp"
#include "sim/behaviours/clock_skills.hpp"
#include "sim/behaviours/communication_skills.hpp"
#include "sim/behaviours/motion_skills.hpp"
#include "sim/behaviours/predicate_skills.hpp"

namespace iinv::sim {

std::unique_ptr<Behaviour> BehaviourRegistry::make(const std::string& skill_name, const std::string& label) const {
  auto it = factories_.find(skill_name);
  if (it == factories_.end()) throw std::out_of_range("skill '" + skill_name + "' has no behaviour in the simulator");
  return it->second(label);
}

std::vector<std::string> BehaviourRegistry::names() const {
  std::vector<std::string> result;
  for (const auto& [name, factory] : factories_) result.push_back(name);
  return result;
}

BehaviourRegistry standard_behaviours(const BehaviourSettings& settings) {
  BehaviourRegistry registry;
  registry.add("prim-push", [settings](const std::string&) { return make_prim_push(settings); });
  registry.add("align", [settings](const std::string&) { return make_align(settings); });
  registry.add("push-track", [settings](const std::string&) { return make_push_track(settings); });
  registry.add("steer", [settings](const std::string&) { return make_steer(settings); });
  registry.add("guarded-move", [settings](const std::string&) { return make_guarded_move(settings); });
  registry.add("spin", [settings](const std::string&) { return make_spin(settings); });
  registry.add("graze", [settings](const std::string&) { return make_graze(settings); });
  registry.add("goto", [settings](const std::string& label) { return make_goto(settings, label); });
  registry.add("wait", [](const std::string&) { return make_wait(); });
  registry.add("blocked?", [settings](const std::string&) { return make_blocked(settings); });
  registry.add("immobilised?", [settings](const std::string&) { return make_immobilised(settings); });
  registry.add("end-of-face?", [settings](const std::string&) { return make_end_of_face(settings); });
  registry.add("active-slip?", [settings](const std::string&) { return make_active_slip(settings); });
  registry.add("schedule-done?", [settings](const std::string&) { return make_schedule_done(settings); });
  registry.add("pass-token", [settings](const std::string& label) { return make_pass_token(settings, label); });
  registry.add("receive-token", [](const std::string&) { return make_receive_token(); });
  registry.add("signal", [settings](const std::string&) { return make_signal(settings); });
  registry.add("signalled?", [](const std::string&) { return make_signalled(); });
  registry.add("coordinate", [settings](const std::string&) { return make_coordinate(settings); });
  registry.add("leg-over?", [settings](const std::string&) { return make_leg_over(settings); });
  return registry;
}

}  // namespace iinv::sim
