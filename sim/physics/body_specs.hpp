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

/// A round synchro-drive robot: one torque-limited drive motor, one steering motor turning wheels and bumper.
struct RobotSpec {
  std::string name = "robot";
  double radius = 0.15;                 ///< [m] a 30 cm base; objects up to 6 diameters = 1.8 m long
  double height = 0.30;                 ///< [m] only for Bullet's collision shapes
  double mass = 2.0;                    ///< [kg] so the 4 kg box is exactly twice a robot's mass
  double drive_force_limit = 25.0;      ///< [N] motor torque / wheel radius; a push beyond it stalls
  double rolling_resistance = 0.5;      ///< [N] force that back-drives an undriven drive train
  double steer_torque_limit = 5.0;      ///< [N m] steering servo torque
  double steer_free_torque = 0.05;      ///< [N m] friction of a steering train that is not driven
  double max_steer_rate = 1.5;          ///< [rad/s] steering servo speed limit
  BumperShape bumper = BumperShape::semicircular;
  double flat_bumper_thickness = 0.02;  ///< [m] the plate of a flat bumper, across the full diameter
};

/// A box (a right extrusion of a rectangle) sliding on the floor with uniform pressure.
struct BoxSpec {
  std::string name = "box";
  double width = 0.51;      ///< [m] extent along the body's x axis
  double length = 0.58;     ///< [m] extent along the body's y axis
  double height = 0.30;     ///< [m] only for collision shapes
  double mass = 3.0;        ///< [kg]
  double floor_friction = 0.35;    ///< Coulomb coefficient box-floor
  double contact_friction = 0.3;   ///< Coulomb coefficient box-bumper and box-wall (Bullet's contacts)
  int footprint_samples_x = 8;     ///< sample points of the floor pressure along x
  int footprint_samples_y = 8;     ///< and along y (uniform grid, equal loads)
};

}  // namespace iinv::sim
