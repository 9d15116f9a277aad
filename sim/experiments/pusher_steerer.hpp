#pragma once
/// Pusher/Steerer (the paper): a box carried between a Pusher and a Steerer running the programs of a
/// two-agent spec protocol (specs/cornell.iinv's pusher-steerer: Lily runs `repeat Pusher`, Tommy
/// `repeat steer`; pusher-steerer-camel: Camel, whose flat bumper realizes align, so its Pusher aligns by
/// mechanics) through ProgramRunner, with no messages between them. Agent 0 pushes from behind, agent 1
/// steers in front. Experiments: arc endurance and the S-curve with contact-mode restriction.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/experiments/reorientation.hpp"
#include "sim/physics/body_specs.hpp"
#include "sim/physics/planar_geometry.hpp"

namespace iinv::sim {

/// A box of the arc experiment: w between the faces the robots touch (along the travel), l the face length.
struct ArcBox {
  double w = 0.51;
  double l = 0.58;
  double mass = 3.0;
};

struct PusherSteererSettings {
  double time_step = 0.002;                                        ///< [s]
  double push_speed = 0.2;                                         ///< [m/s]
  double floor_friction_low = 0.30, floor_friction_high = 0.40;    ///< box-floor mu, uniform per run
  double contact_friction_low = 0.6, contact_friction_high = 0.8;  ///< box-bumper (rubber) mu, uniform per run
  double start_offset = 0.01;                                      ///< [m] Pusher's lateral start offset, uniform +-
  double start_heading_noise = 0.03;                               ///< [rad] both robots' start headings, uniform +-
  /// [N] resistance of the Steerer's unpowered, geared drive train to being back-driven: rolling
  /// resistance C_rr m g (0.01-0.02 for hard tyres: 0.4-0.8 N at 4 kg) plus the gearhead's drag (about as
  /// much again). The box can press on the Steerer's bumper only this hard, and friction there (the only
  /// lateral force a round bumper passes to a flat face besides the normal) is at most mu times it, while
  /// turning the box on radius R takes about mu_floor m g w / (6 R) at its front (docs/simulator.md, "Why
  /// the Steerer's back-drive force decides"): 0.5 N loses every box within 230 deg, 3 N carries the two
  /// 58 cm boxes to the cap everywhere.
  double steerer_backdrive_force = 1.5;
  double cap_degrees = 1440.0;           ///< stop counting here (four circles)
  double steerer_contact_timeout = 0.5;  ///< [s] Steerer without the box this long: control lost
  double pusher_contact_timeout = 2.0;   ///< [s] Pusher without the box this long: control lost
  /// [m] the Steerer farther than this from the commanded circle has strayed: the run ends there (the
  /// arc is measured along the commanded circle, not about its centre from wherever the pair drifted).
  double stray_tolerance = 0.25;
  // The robots' wheels and motors (docs/simulator.md, "Wheel traction"); the same for Pusher and Steerer.
  Traction traction = Traction::coulomb;
  double wheel_friction = 0.6;    ///< rubber tyres on a hard floor
  double robot_mass = 4.0;        ///< [kg] its grip 0.6 m g = 23.5 N matches the drive's 25 N stall force
  double drive_force = 25.0;      ///< [N] the drive's stall force at the wheels
  double drive_free_speed = 0.6;  ///< [m/s] the drive's no-load speed
  /// [1/rad] the tyres' cornering stiffness per unit normal load: 1:10-scale RC cars' rubber tyres (the
  /// F1TENTH vehicle model: 4.7 front, 5.5 rear); the Steerer drifts at slip angle F / (C m g).
  double cornering_stiffness = 5.0;
  double relaxation_length = 0.03;  ///< [m] the tyres' relaxation length, about a small wheel's contact length
  /// [m] the Steerer's wheels slid sideways this far in total (beyond the drift of their slip angle, which
  /// is how a tyre corners): it no longer steers the box.
  double slip_limit = 0.05;
  /// [s] the Pusher's wheels below 20 % of the commanded speed this long: stalled (blocked? plus margin).
  double stall_time = 1.0;
  bool record_trajectory = false;
  double record_interval = 0.1;  ///< [s]
};

struct TrajectorySample {
  double time = 0.0;
  Pose2 box, pusher, steerer;
};

/// Why an arc run ended.
enum class ArcEnding {
  capped,
  steerer_lost_contact,
  pusher_lost_contact,
  strayed,
  steerer_slipped,
  pusher_stalled,
  time_limit
};
const char* arc_ending_name(ArcEnding ending);

struct ArcResult {
  double degrees = 0.0;  ///< arc the box centre swept about the circle's centre before control was lost
  bool capped = false;   ///< reached cap_degrees
  ArcEnding ending = ArcEnding::time_limit;
  double simulated_time = 0.0;
  double steerer_radius_error = 0.0;     ///< max |distance of the Steerer from the circle centre - R| [m]
  double steerer_side_slip = 0.0;        ///< [m] the Steerer's wheels slid sideways this far in total
  double steerer_drift = 0.0;            ///< [m] the Steerer's sideways motion in total, slip-angle drift included
  double steerer_mean_slip_angle = 0.0;  ///< [rad] the Steerer's tyres' mean |slip angle| over the run
  double pusher_spin_time = 0.0;         ///< [s] the Pusher's wheels spun (traction saturated) this long
  std::vector<TrajectorySample> trajectory;
};

/// One arc-endurance run of a bound two-agent protocol: counter-clockwise circle of `radius` [m].
ArcResult run_arc_trial(const ProtocolBinding& binding, const PusherSteererSettings& settings, const ArcBox& box,
                        double radius, std::uint64_t seed);

struct SCurveResult {
  bool completed = false;        ///< four semicircles or 9 m before control was lost
  double distance = 0.0;         ///< [m] travelled by the box centre
  double achieved_radius = 0.0;  ///< [m] the box centre's path length / its turn (signed within each semicircle)
  double outside_band = 0.0;     ///< fraction of the Steerer's contact time in modes outside [low, high]
  int widest_mode_offset = 0;    ///< the largest |mode - 8| the Steerer's bumper read
  std::vector<TrajectorySample> trajectory;
};

/// One S-curve run: alternating semicircles of `radius`, following the arc only in modes [low, high].
SCurveResult run_scurve_trial(const ProtocolBinding& binding, const PusherSteererSettings& settings, const ArcBox& box,
                              double radius, int good_mode_low, int good_mode_high, std::uint64_t seed);

/// The paper's boxes: 51x58 cm 3 kg, 35x23 cm 2 kg, 33x58 cm 4 kg.
std::vector<ArcBox> paper_arc_boxes();
/// The paper's radii: 1000, 1500, 2000, 2500 mm.
std::vector<double> paper_arc_radii();

}  // namespace iinv::sim
