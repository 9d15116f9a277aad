// Role swapping (docs/background.md §4, back-and-fill) from specs/back-and-fill.iinv: two Lilies swap the Pusher and
// Steerer roles on their clocks, with no message, and the box goes forward and back.
#include <gtest/gtest.h>

#include <cmath>

#include "calculus/signature.hpp"
#include "sim/campaign/campaign.hpp"
#include "sim/experiments/back_and_fill.hpp"
#include "sim/physics/random.hpp"

namespace iinv::sim {
namespace {

struct Bound {
  std::unique_ptr<LoadedSpec> spec;
  std::optional<ProtocolBinding> binding;
  calc::Signature signature;
};

Bound bind_back_and_fill() {
  Bound b;
  b.spec = load_spec(IINV_SOURCE_DIR "/specs/back-and-fill.iinv");
  EXPECT_TRUE(b.spec->ok);
  const calc::Protocol* protocol = b.spec->model.protocol("back-and-fill");
  diag::Diagnostics diags;
  b.binding = bind_protocol(*protocol, b.spec->model.skills, b.spec->model.resources, standard_behaviours(), diags, {});
  b.signature = calc::signature(b.spec->model.resources, b.spec->model.skills, *protocol);
  return b;
}

// Expected by hand: a leg is leg_time = 6 s at the push speed 0.2 m/s, 1.2 m, less the hand-over at each
// swap (the new Pusher's drive spins up while the old one stops: measured about 0.1 m); so more than
// 0.8 x 1.2 m each way, forward on even legs (agent 1 pushes first) and back on odd ones. The legs are
// straight, so the box keeps its heading to within the start noise (0.03 rad) plus drift.
TEST(BackAndFill, TheBoxGoesForwardAndBackEveryLegWithoutAMessage) {
  const Bound b = bind_back_and_fill();
  ASSERT_TRUE(b.binding);
  const BackAndFillSettings settings;
  const double leg_distance = settings.pair.push_speed * settings.leg_time;
  for (std::uint64_t run = 0; run < 3; ++run) {
    const BackAndFillResult r = run_back_and_fill_trial(*b.binding, b.signature, settings, trial_seed(1, run));
    EXPECT_FALSE(r.lost_control) << "run " << run << " at " << r.simulated_time << " s";
    ASSERT_EQ(r.legs.size(), static_cast<std::size_t>(settings.legs));
    for (std::size_t k = 0; k < r.legs.size(); ++k) {
      const double moved = r.legs[k].end_x - r.legs[k].start_x;
      const double direction = k % 2 == 0 ? 1.0 : -1.0;
      EXPECT_GT(direction * moved, 0.8 * leg_distance) << "run " << run << " leg " << k;
      EXPECT_LT(std::abs(r.legs[k].end_theta), 0.1) << "run " << run << " leg " << k;
    }
    EXPECT_TRUE(r.record.messages.empty());
    EXPECT_TRUE(r.signature_violations.empty()) << r.signature_violations.front();
    for (const auto& used : r.record.resources_used) EXPECT_TRUE(used.count("clock")) << "both swap on their clocks";
  }
}

}  // namespace
}  // namespace iinv::sim
