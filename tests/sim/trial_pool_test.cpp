// Trials give the same results for any thread count and shard split (seeds depend on the index only).
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/physics/random.hpp"
#include "sim/physics/state_hash.hpp"
#include "sim/runner/trial_pool.hpp"

namespace iinv::sim {
namespace {

std::uint64_t short_trial(std::uint64_t index) {
  Random random(trial_seed(42, index));
  PlanarWorld world(0.002);
  world.add_box(BoxSpec{}, {0, 0, random.uniform(-0.5, 0.5)});
  const RobotId robot = world.add_robot(RobotSpec{}, {random.uniform(-0.1, 0.1), -0.5, 1.5707963});
  world.wheels(robot).drive(0.2);
  for (int i = 0; i < 300; ++i) world.step();
  return hash_world_state(world);
}

TEST(TrialPool, SameResultsForAnyThreadCountAndShards) {
  const auto one = run_trials<std::uint64_t>(6, 1, {}, short_trial);
  const auto two = run_trials<std::uint64_t>(6, 2, {}, short_trial);
  EXPECT_EQ(one, two);
  auto first = run_trials<std::uint64_t>(6, 2, {0, 2}, short_trial);
  const auto second = run_trials<std::uint64_t>(6, 1, {1, 2}, short_trial);
  first.insert(first.end(), second.begin(), second.end());
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first, one);
}

}  // namespace
}  // namespace iinv::sim
