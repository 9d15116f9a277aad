#include "sim/behaviours/clock_skills.hpp"

#include <cmath>

namespace iinv::sim {

namespace {

// The legs are a fixed schedule on each robot's own clock, so robots that started together swap
// together; the only state is the index of the leg the question was first asked in.
class LegOver : public Behaviour {
 public:
  explicit LegOver(double leg_time) : leg_time_(leg_time) {}
  void start(AgentIo& io) override { leg_ = leg_index(io); }
  Status tick(AgentIo& io) override { return leg_index(io) > leg_ ? Status::success : Status::failure; }

 private:
  long leg_index(AgentIo& io) const { return static_cast<long>(std::floor(io.clock() / leg_time_ + 1e-9)); }
  double leg_time_;
  long leg_ = 0;
};

}  // namespace

std::unique_ptr<Behaviour> make_leg_over(const BehaviourSettings& settings) {
  return std::make_unique<LegOver>(settings.leg_time);
}

}  // namespace iinv::sim
