#pragma once
/// One push of a box by a frictionless point pusher, then its release (`iinv sim push`): what a user needs
/// to validate the floor model against the quasi-static limit surface themselves. The pusher holds the
/// velocity of the point at `offset` along the rear face (the face y = -length/2, pushed along +y) at
/// `speed`; after `distance` of pusher travel it lets go and the box slides to rest.
#include "sim/physics/body_specs.hpp"

namespace iinv::sim {

struct SinglePushSettings {
  BoxSpec box;
  double offset = 0.0;       ///< [m] push point from the face's centre, along the box's x axis
  double speed = 0.1;        ///< [m/s] of the pushed point, along the box's y axis (turning with it)
  double distance = 0.3;     ///< [m] of pusher travel
  double transient = 0.05;   ///< [m] of travel left out of the heading rate (the start from rest)
  double time_step = 0.002;  ///< [s]
};

struct SinglePushResult {
  double heading_rate = 0.0;   ///< [rad/m] the box's turn per metre of pusher travel, after the transient
  double push_rotation = 0.0;  ///< [rad] turned while pushed
  double stop_distance = 0.0;  ///< [m] the centre's slide after release
  double stop_rotation = 0.0;  ///< [rad] turned after release
  double release_speed = 0.0;  ///< [m/s] the centre's speed at release
  double stop_time = 0.0;      ///< [s] from release to rest
};

SinglePushResult run_single_push(const SinglePushSettings& settings);

}  // namespace iinv::sim
