// Pusher/Steerer arc endurance: the regression behind docs/simulator.md "Why the Steerer needs a geared
// drive's resistance". Expected outcomes come from the friction-cone argument there, not from runs.
#include <gtest/gtest.h>

#include "sim/experiments/pusher_steerer.hpp"
#include "sim/physics/random.hpp"
#include "cornell_pair.hpp"

namespace iinv::sim {
namespace {

// The 51x58 cm 3 kg box on R = 1 m. Turning it needs a lateral push at its front of about
// M / (w/2) with M = mu_floor m g (w^2 + l^2) / (12 R) = 0.35 * 29.4 * 0.59 / 12 = 0.51 N m, so
// about 2 N; the Steerer's bumper friction can give at most mu_contact * F.
ArcResult arc(double steerer_backdrive, double cap) {
  PusherSteererSettings settings;
  settings.steerer_backdrive_force = steerer_backdrive;
  settings.cap_degrees = cap;
  return run_arc_trial(cornell_pair(), settings, paper_arc_boxes()[0], 1.0, trial_seed(1, 0));
}

TEST(PusherSteererArc, SteererWithGearedBackdriveCarriesBoxHalfACircle) {
  // F = 3 N: mu F = 1.8-2.4 N covers the ~2 N; the paper carries this box for hundreds of degrees.
  const ArcResult result = arc(3.0, 180.0);
  EXPECT_TRUE(result.capped) << result.degrees;
}

TEST(PusherSteererArc, SteererThatBarelyResistsLosesTheBoxBeforeHalfACircle) {
  // F = 0.5 N: mu F <= 0.4 N, a fifth of what turning the box needs, so the contact slides off the face.
  const ArcResult result = arc(0.5, 180.0);
  EXPECT_FALSE(result.capped) << result.degrees;
}

}  // namespace
}  // namespace iinv::sim
