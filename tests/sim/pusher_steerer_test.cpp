// Pusher/Steerer arc endurance: the regression behind docs/simulator.md "Why the Steerer's back-drive force
// decides". Expected outcomes come from the friction-cone argument there, not from runs.
#include <gtest/gtest.h>

#include "cornell_pair.hpp"
#include "sim/experiments/pusher_steerer.hpp"
#include "sim/physics/random.hpp"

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

namespace iinv::sim {
namespace {

// The 33x58 cm 4 kg box behind 2 kg robots on a floor of mu 0.40: pushing it takes 0.40 * 4 * 9.81 =
// 15.7 N plus the Steerer's 3 N, 18.7 N. Under coulomb traction the Pusher's grip is 0.6 * 2 * 9.81 =
// 11.8 N, so its wheels spin and it stalls before the box has turned 5 deg; with ideal wheels its 25 N
// motor moves it (at the line's 0.6 (1 - 18.7 / 25) = 0.15 m/s) to the 20 deg cap.
TEST(PusherSteererArc, LightPusherStallsUnderCoulombTractionOnly) {
  for (const Traction traction : {Traction::coulomb, Traction::ideal}) {
    PusherSteererSettings settings;
    settings.traction = traction;
    settings.robot_mass = 2.0;
    settings.floor_friction_low = settings.floor_friction_high = 0.40;
    settings.cap_degrees = 20.0;
    const ArcResult result = run_arc_trial(cornell_pair(), settings, paper_arc_boxes()[2], 1.0, trial_seed(1, 0));
    if (traction == Traction::coulomb) {
      EXPECT_EQ(result.ending, ArcEnding::pusher_stalled) << arc_ending_name(result.ending);
      EXPECT_LT(result.degrees, 5.0);
      EXPECT_GT(result.pusher_spin_time, 0.5);
    } else {
      EXPECT_EQ(result.ending, ArcEnding::capped) << arc_ending_name(result.ending);
    }
  }
}

}  // namespace
}  // namespace iinv::sim
