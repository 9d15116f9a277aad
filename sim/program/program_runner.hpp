#pragma once
/// Runs an agent's calc::Program (sequence, parallel, until, repeat, if-then-else, skip, skills and
/// predicate conditions) on the simulator's behaviours, one control tick per world step.
///
/// Composite skills are unfolded into their spec bodies, so editing a spec's program changes what runs;
/// primitive skills come from the BehaviourRegistry by name, with the label (`goto(corner)`: "corner")
/// as the behaviour's parameter. A primitive skill with no behaviour is an error naming it, raised when
/// the runner is built, before any simulation.
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include "calculus/skills.hpp"
#include "sim/behaviours/behaviour.hpp"

namespace iinv::sim {

/// What the runner needs to know of a skill table entry.
struct SkillView {
  std::string name;
  bool composite = false;
  const calc::Program* body = nullptr;
};
using SkillLookup = std::function<SkillView(calc::SkillId)>;

/// A lookup over an elaborated skill table (which must outlive the runner).
inline SkillLookup skill_lookup(const calc::SkillTable& table) {
  return [&table](calc::SkillId id) {
    const calc::Skill& skill = table[id];
    return SkillView{skill.name, skill.composite, &skill.body};
  };
}

/// A spec skill the simulator cannot run (no behaviour for a primitive, or a cycle of composites).
class MissingBehaviour : public std::runtime_error {
 public:
  explicit MissingBehaviour(const std::string& skill)
      : std::runtime_error("skill '" + skill + "' has no behaviour in the simulator"), skill_(skill) {}
  const std::string& skill() const { return skill_; }

 private:
  std::string skill_;
};

class ProgramNode;

class ProgramRunner {
 public:
  /// `mechanics_skills`: skills the agent's body performs by task mechanics (a flat bumper realizes
  /// align): they run as skip, the physics doing the work.
  ProgramRunner(const calc::Program& program, const SkillLookup& skills, const BehaviourRegistry& registry,
                const std::set<std::string>& mechanics_skills = {});
  ~ProgramRunner();
  ProgramRunner(ProgramRunner&&) noexcept;

  /// One control tick; returns running until the whole program has succeeded or failed.
  Status tick(AgentIo& io);
  bool finished() const { return finished_; }

 private:
  std::unique_ptr<ProgramNode> root_;
  bool started_ = false;
  bool finished_ = false;
  Status final_ = Status::running;
};

}  // namespace iinv::sim
