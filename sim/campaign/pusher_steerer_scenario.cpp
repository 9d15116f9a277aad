#include "sim/campaign/pusher_steerer_scenario.hpp"

#include <unistd.h>

#include <iostream>

#include "sim/campaign/named_inputs.hpp"

namespace iinv::sim {

ScenarioSettings pusher_steerer_scenario_defaults() {
  const PusherSteererSettings d;
  ScenarioSettings s;
  s.time_step = d.time_step;
  s.floor_friction = {d.floor_friction_low, d.floor_friction_high};
  s.contact_friction = {d.contact_friction_low, d.contact_friction_high};
  s.placement_noise = d.start_offset;
  s.heading_noise = d.start_heading_noise;
  s.backdrive_force = d.steerer_backdrive_force;
  s.traction = d.traction == Traction::coulomb ? WheelTraction::coulomb : WheelTraction::ideal;
  s.wheel_friction = d.wheel_friction;
  s.robot_mass = d.robot_mass;
  s.drive_force = d.drive_force;
  s.drive_free_speed = d.drive_free_speed;
  s.cornering_stiffness = d.cornering_stiffness;
  s.relaxation_length = d.relaxation_length;
  s.stray_tolerance = d.stray_tolerance;
  s.slip_limit = d.slip_limit;
  return s;
}

PusherSteererSettings pusher_steerer_settings(const ScenarioSettings& s) {
  PusherSteererSettings p;
  p.time_step = s.time_step;
  p.floor_friction_low = s.floor_friction.low;
  p.floor_friction_high = s.floor_friction.high;
  p.contact_friction_low = s.contact_friction.low;
  p.contact_friction_high = s.contact_friction.high;
  p.start_offset = s.placement_noise;
  p.start_heading_noise = s.heading_noise;
  p.steerer_backdrive_force = s.backdrive_force;
  p.traction = s.traction == WheelTraction::coulomb ? Traction::coulomb : Traction::ideal;
  p.wheel_friction = s.wheel_friction;
  p.robot_mass = s.robot_mass;
  p.drive_force = s.drive_force;
  p.drive_free_speed = s.drive_free_speed > 0.0 ? s.drive_free_speed : 1e30;
  p.cornering_stiffness = s.cornering_stiffness;
  p.relaxation_length = s.relaxation_length;
  p.stray_tolerance = s.stray_tolerance;
  p.slip_limit = s.slip_limit;
  return p;
}

std::optional<PusherSteererSettings> load_pusher_steerer_settings(LoadedSpec& spec, const std::string& name) {
  if (name.empty()) return PusherSteererSettings{};
  diag::Diagnostics diags;
  std::optional<ScenarioSettings> settings;
  const diag::Span named = command_line_spans(spec, {"--scenario", name}).back();
  if (has_scenario(spec, name, named, diags))
    settings = scenario_settings(spec, name, {}, pusher_steerer_scenario_defaults());
  if (!settings) {
    diag::print_all(std::cerr, *spec.sources, diags, isatty(STDERR_FILENO) != 0);
    return std::nullopt;
  }
  return pusher_steerer_settings(*settings);
}

}  // namespace iinv::sim
