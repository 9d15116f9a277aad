// Pusher/Steerer arc endurance: the regression behind docs/simulator.md "Why the Steerer's back-drive force
// decides". Expected outcomes come from the friction-cone argument there, not from runs.
#include <gtest/gtest.h>

#include "cornell_pair.hpp"
#include "sim/experiments/pusher_steerer.hpp"
#include "sim/physics/random.hpp"

namespace iinv::sim {
namespace {

// The 51x58 cm 3 kg box on R = 1 m (docs/simulator.md, "What the pair's kinematics decide"). The pair turns
// like a car whose rear axle is the Pusher, so the box crabs and the Steerer must pull its front inward
// with f = mu_floor m g (d/2 + w/12) / R, d = w/2 + r = 0.405 m: 2.16-2.88 N for mu_floor 0.30-0.40. The
// round bumper, turned phi ~ 41 deg from the face (asin(L/R) = 54 deg for a rigid car), gives at most
// mu_c F / (cos phi - mu_c sin phi) for mu_c 0.6-0.8.
ArcResult arc(double steerer_backdrive, double cap) {
  PusherSteererSettings settings;
  settings.steerer_backdrive_force = steerer_backdrive;
  settings.cap_degrees = cap;
  return run_arc_trial(cornell_pair(), settings, paper_arc_boxes()[0], 1.0, trial_seed(1, 0));
}

TEST(PusherSteererArc, SteererWithGearedBackdriveCarriesBoxHalfACircle) {
  // F = 3 N: at least 0.6 * 3 / (0.755 - 0.6 * 0.656) = 5.0 N, above the 2.88 N at most needed.
  const ArcResult result = arc(3.0, 180.0);
  EXPECT_TRUE(result.capped) << result.degrees;
}

TEST(PusherSteererArc, SteererThatBarelyResistsLosesTheBoxBeforeHalfACircle) {
  // F = 0.5 N: at most 0.8 * 0.5 / (0.755 - 0.8 * 0.656) = 1.7 N, below the 2.16 N at least needed, so the
  // contact slides off the face.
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

namespace iinv::sim {
namespace {

// The S-curve's achieved radius is the box centre's path length over its turn, summed with its sign within
// each semicircle. The Steerer's heading turns by its arc length / R: 9.04 m / 1.5 m = 6.03 rad in the
// run (1.92 semicircles). The box lags the Steerer's heading by at most phi = asin(L/R) = 33 deg = 0.58 rad
// (L = 0.81 m for the 51 cm box; docs/simulator.md), once at the reversal and once at the end, and its
// centre's motion leaves its axis by the crab angle d / R = 0.405 / 1.5 = 0.27 rad, which flips at the
// reversal and stays at the end. So its path turns by between 6.03 - 2 * 0.58 - 2 * 0.27 = 4.33 and
// 6.03 + 2 * 0.27 = 6.57 rad, and the radius lies in [9.04 / 6.57, 9.04 / 4.33] = [1.38, 2.09] m. Summing
// the chords' absolute turns instead counted the Pusher's push/align wiggle and gave about 0.9 m for Lily.
TEST(PusherSteererSCurve, AchievedRadiusIsThePathsNotItsWiggle) {
  for (const char* protocol : {"pusher-steerer", "pusher-steerer-camel"}) {
    const SCurveResult result = run_scurve_trial(cornell_pair(protocol), PusherSteererSettings{}, paper_arc_boxes()[0],
                                                 1.5, 3, 13, trial_seed(1, 0));
    EXPECT_TRUE(result.completed) << protocol;
    EXPECT_GE(result.achieved_radius, 1.38) << protocol;
    EXPECT_LE(result.achieved_radius, 2.09) << protocol;
  }
}

}  // namespace
}  // namespace iinv::sim
