#pragma once
/// The simulated bodies' physical parameters, with the defaults docs/simulator.md justifies.
#include <string>

namespace iinv::sim {

/// Standard gravity [m/s^2]; the floor's normal load is m * g.
inline constexpr double standard_gravity = 9.81;

enum class BumperShape {
  semicircular,  ///< the Cornell robots' forward 8-button ring (Lily, Tommy)
  flat,          ///< a flat plate across the front (Camel): line contact aligns it passively
};

/// How the wheels meet the floor (docs/simulator.md, "Wheel traction").
enum class Traction {
  ideal,    ///< the paper's model: wheels never slip sideways, the drive is bounded by its motor only
  coulomb,  ///< Coulomb friction mu_w m g shared by the drive and side forces: side-slip and spin-out
};

/// A round synchro-drive robot: one torque-limited drive motor, one steering motor turning wheels and bumper.
struct RobotSpec {
  std::string name = "robot";
  double radius = 0.15;             ///< [m] a 30 cm base; objects up to 6 diameters = 1.8 m long
  double height = 0.30;             ///< [m] only for Bullet's collision shapes
  double mass = 2.0;                ///< [kg] so the 4 kg box is exactly twice a robot's mass
  double drive_force_limit = 25.0;  ///< [N] motor torque / wheel radius; a push beyond it stalls
  double rolling_resistance = 0.5;  ///< [N] force that back-drives an undriven drive train
  double steer_torque_limit = 5.0;  ///< [N m] steering servo torque
  double steer_free_torque = 0.05;  ///< [N m] friction of a steering train that is not driven
  double max_steer_rate = 1.5;      ///< [rad/s] steering servo speed limit
  /// [m/s] the drive's no-load speed: a DC gearmotor's force falls linearly from drive_force_limit at
  /// rest to 0 here, so a loaded drive slows (and stalls once the load exceeds the stall force).
  /// Infinite (the default): the force limit holds at every speed.
  double drive_free_speed = 1e30;
  Traction traction = Traction::ideal;
  double wheel_friction = 0.6;       ///< rubber tyre on a hard floor, static (Coulomb) coefficient
  double wheel_kinetic_ratio = 0.8;  ///< sliding / static coefficient of the tyres
  double wheel_base_radius = 0.1;    ///< [m] wheels' distance from the centre: the yaw torque the
                                     ///< floor can hold is mu_w m g times this
  /// [1/rad] the tyres' cornering stiffness per unit normal load, C_alpha / (m g) (coulomb traction): a
  /// rolling robot carrying a side force F drifts sideways at slip angle F / (C_alpha), |v| F / C_alpha
  /// [m/s]. 0: rigid tyres (no slip angle below the grip), the model before.
  double cornering_stiffness = 0.0;
  /// [m] the tyres' relaxation length: the slip angle follows the side force averaged over this much
  /// rolling (a tyre's lateral response builds up over about its contact length).
  double relaxation_length = 0.03;
  BumperShape bumper = BumperShape::semicircular;
  double flat_bumper_thickness = 0.02;  ///< [m] the plate of a flat bumper, across the full diameter
};

/// A box (a right extrusion of a rectangle) sliding on the floor with uniform pressure.
struct BoxSpec {
  std::string name = "box";
  double width = 0.51;            ///< [m] extent along the body's x axis
  double length = 0.58;           ///< [m] extent along the body's y axis
  double height = 0.30;           ///< [m] only for collision shapes
  double mass = 3.0;              ///< [kg]
  double floor_friction = 0.35;   ///< Coulomb coefficient box-floor
  double contact_friction = 0.3;  ///< Coulomb coefficient box-bumper and box-wall (Bullet's contacts)
  int footprint_samples_x = 8;    ///< sample points of the floor pressure along x
  int footprint_samples_y = 8;    ///< and along y (uniform grid, equal loads)
};

}  // namespace iinv::sim
