#include "sim/program/program_runner.hpp"

#include <vector>

namespace iinv::sim {

class ProgramNode {
 public:
  virtual ~ProgramNode() = default;
  virtual void start(AgentIo& io) = 0;
  virtual Status tick(AgentIo& io) = 0;
};

namespace {

using NodePtr = std::unique_ptr<ProgramNode>;

class SkillNode : public ProgramNode {
 public:
  explicit SkillNode(std::unique_ptr<Behaviour> behaviour) : behaviour_(std::move(behaviour)) {}
  void start(AgentIo& io) override { behaviour_->start(io); }
  Status tick(AgentIo& io) override { return behaviour_->tick(io); }

 private:
  std::unique_ptr<Behaviour> behaviour_;
};

class SkipNode : public ProgramNode {
 public:
  void start(AgentIo&) override {}
  Status tick(AgentIo&) override { return Status::success; }
};

// Each child at most once per tick, so instantaneous steps chain without looping forever.
class SequenceNode : public ProgramNode {
 public:
  explicit SequenceNode(std::vector<NodePtr> children) : children_(std::move(children)) {}
  void start(AgentIo& io) override {
    current_ = 0;
    if (!children_.empty()) children_[0]->start(io);
  }
  Status tick(AgentIo& io) override {
    while (current_ < children_.size()) {
      const Status status = children_[current_]->tick(io);
      if (status != Status::success) return status;
      if (++current_ < children_.size()) children_[current_]->start(io);
    }
    return Status::success;
  }

 private:
  std::vector<NodePtr> children_;
  std::size_t current_ = 0;
};

// All children tick every control step; done when all succeeded, failed as soon as one fails.
class ParallelNode : public ProgramNode {
 public:
  explicit ParallelNode(std::vector<NodePtr> children) : children_(std::move(children)), done_(children_.size()) {}
  void start(AgentIo& io) override {
    for (std::size_t i = 0; i < children_.size(); ++i) {
      done_[i] = false;
      children_[i]->start(io);
    }
  }
  Status tick(AgentIo& io) override {
    bool all_done = true;
    for (std::size_t i = 0; i < children_.size(); ++i) {
      if (done_[i]) continue;
      const Status status = children_[i]->tick(io);
      if (status == Status::failure) return Status::failure;
      done_[i] = status == Status::success;
      all_done = all_done && done_[i];
    }
    return all_done ? Status::success : Status::running;
  }

 private:
  std::vector<NodePtr> children_;
  std::vector<bool> done_;
};

// A condition's predicates are monitored together: every one ticks on every evaluation (their timers
// advance), then the disjunction of conjunctions is taken.
class ConditionMonitor {
 public:
  struct Term {
    bool negated = false;
    NodePtr predicate;
  };
  std::vector<std::vector<Term>> any_of_all;

  void start(AgentIo& io) {
    for (auto& all : any_of_all)
      for (auto& term : all) term.predicate->start(io);
  }
  bool evaluate(AgentIo& io) {
    bool any = false;
    for (auto& all : any_of_all) {
      bool every = true;
      for (auto& term : all) {
        const bool value = term.predicate->tick(io) == Status::success;
        every = every && (value != term.negated);
      }
      any = any || every;
    }
    return any;
  }
};

class UntilNode : public ProgramNode {
 public:
  UntilNode(NodePtr body, ConditionMonitor condition) : body_(std::move(body)), condition_(std::move(condition)) {}
  void start(AgentIo& io) override {
    body_->start(io);
    condition_.start(io);
  }
  Status tick(AgentIo& io) override {
    if (condition_.evaluate(io)) return Status::success;
    return body_->tick(io);
  }

 private:
  NodePtr body_;
  ConditionMonitor condition_;
};

// Restarts its body forever (after success or failure); a body that ends in the tick it started waits
// for the next tick, so `repeat skip` idles instead of hanging.
class RepeatNode : public ProgramNode {
 public:
  explicit RepeatNode(NodePtr body) : body_(std::move(body)) {}
  void start(AgentIo& io) override { body_->start(io); }
  Status tick(AgentIo& io) override {
    if (body_->tick(io) != Status::running) body_->start(io);
    return Status::running;
  }

 private:
  NodePtr body_;
};

class IfNode : public ProgramNode {
 public:
  IfNode(ConditionMonitor condition, NodePtr then_branch, NodePtr else_branch)
      : condition_(std::move(condition)), then_(std::move(then_branch)), else_(std::move(else_branch)) {}
  void start(AgentIo& io) override {
    condition_.start(io);
    chosen_ = nullptr;
  }
  Status tick(AgentIo& io) override {
    if (!chosen_) {
      chosen_ = condition_.evaluate(io) ? then_.get() : else_.get();
      if (!chosen_) return Status::success;  // no else branch
      chosen_->start(io);
    }
    return chosen_->tick(io);
  }

 private:
  ConditionMonitor condition_;
  NodePtr then_;
  NodePtr else_;
  ProgramNode* chosen_ = nullptr;
};

class Builder {
 public:
  Builder(const SkillLookup& skills, const BehaviourRegistry& registry, const std::set<std::string>& mechanics)
      : skills_(skills), registry_(registry), mechanics_(mechanics) {}

  NodePtr build(const calc::Program& program) {
    using Op = calc::Program::Op;
    switch (program.op) {
      case Op::skip: return std::make_unique<SkipNode>();
      case Op::skill: return skill(program.skill, program.label);
      case Op::sequence: return std::make_unique<SequenceNode>(children(program));
      case Op::parallel: return std::make_unique<ParallelNode>(children(program));
      case Op::until: return std::make_unique<UntilNode>(build(program.children.at(0)), condition(program.condition));
      case Op::repeat: return std::make_unique<RepeatNode>(build(program.children.at(0)));
      case Op::if_then_else:
        return std::make_unique<IfNode>(condition(program.condition), build(program.children.at(0)),
                                        program.children.size() > 1 ? build(program.children[1]) : nullptr);
    }
    return std::make_unique<SkipNode>();
  }

 private:
  NodePtr skill(calc::SkillId id, const std::string& label) {
    const SkillView view = skills_(id);
    if (mechanics_.count(view.name)) return std::make_unique<SkipNode>();
    if (view.composite && view.body) {
      for (calc::SkillId open : unfolding_)
        if (open == id) throw MissingBehaviour(view.name + " (recursive composite)");
      unfolding_.push_back(id);
      NodePtr body = build(*view.body);
      unfolding_.pop_back();
      return body;
    }
    if (!registry_.has(view.name)) throw MissingBehaviour(view.name);
    return std::make_unique<SkillNode>(registry_.make(view.name, label));
  }
  std::vector<NodePtr> children(const calc::Program& program) {
    std::vector<NodePtr> result;
    for (const auto& child : program.children) result.push_back(build(child));
    return result;
  }
  ConditionMonitor condition(const calc::Condition& condition) {
    ConditionMonitor monitor;
    for (const auto& all : condition.any_of_all) {
      std::vector<ConditionMonitor::Term> terms;
      for (const auto& predicate : all) terms.push_back({predicate.negated, skill(predicate.skill, {})});
      monitor.any_of_all.push_back(std::move(terms));
    }
    return monitor;
  }

  const SkillLookup& skills_;
  const BehaviourRegistry& registry_;
  const std::set<std::string>& mechanics_;
  std::vector<calc::SkillId> unfolding_;
};

}  // namespace

ProgramRunner::ProgramRunner(const calc::Program& program, const SkillLookup& skills, const BehaviourRegistry& registry,
                             const std::set<std::string>& mechanics_skills)
    : root_(Builder(skills, registry, mechanics_skills).build(program)) {}

ProgramRunner::~ProgramRunner() = default;
ProgramRunner::ProgramRunner(ProgramRunner&&) noexcept = default;

Status ProgramRunner::tick(AgentIo& io) {
  if (finished_) return final_;
  if (!started_) {
    root_->start(io);
    started_ = true;
  }
  const Status status = root_->tick(io);
  if (status != Status::running) {
    finished_ = true;
    final_ = status;
  }
  return status;
}

}  // namespace iinv::sim
