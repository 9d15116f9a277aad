#pragma once
/// The Cornell robots' forward semicircular bumper: 8 buttons over [-90 deg, +90 deg] of the heading
/// (button 1 at the right, -90 deg), 22.5 deg each. A contact presses the button under it, and both
/// neighbours' buttons when it is within 3.75 deg of their boundary, so the 15 contact modes are: odd
/// mode 2k-1 = button k alone, even mode 2k = buttons k and k+1 (a 7.5 deg zone). Mode m is centred on
/// -90 + 11.25 m degrees; mode 8 is straight ahead.
#include <cstdint>

#include "sim/physics/planar_world.hpp"

namespace iinv::sim {

inline constexpr int bumper_button_count = 8;
inline constexpr int bumper_mode_count = 15;
inline constexpr double bumper_pair_zone_degrees = 7.5;

/// Buttons pressed (bit k-1 for button k) by a contact at `angle` [rad] from the heading (CCW positive).
std::uint8_t bumper_buttons_for_angle(double angle);
/// The contact mode 1..15 of a set of pressed buttons, 0 for none. A set that is not one button or two
/// adjacent ones (two separate contacts) gives the mode nearest to the mean of the pressed buttons.
int bumper_mode_for_buttons(std::uint8_t buttons);
/// The angle [rad] at the centre of mode 1..15.
double bumper_mode_angle(int mode);

struct BumperReading {
  std::uint8_t buttons = 0;
  int mode = 0;                  ///< 0: no contact
  bool touching_object = false;  ///< the contact is with a manipulated object (not a wall or robot)
  ObjectId object = 0;
  double contact_slip_speed = 0.0;  ///< relative tangential speed at the contact [m/s] (a slip sensor)
};

/// Reads the bumper from Bullet's contact manifolds (contacts within 2 mm count as pressed).
BumperReading read_bumper(const PlanarWorld& world, RobotId robot);

}  // namespace iinv::sim
