#pragma once
/// Pusher/Steerer's settings as scenario keys (`iinv sim arc|scurve --scenario NAME`): the experiment's
/// own defaults (docs/simulator.md, "Pusher/Steerer's parameters") under the spec's scenario block.
#include <optional>
#include <string>

#include "sim/campaign/campaign.hpp"
#include "sim/experiments/pusher_steerer.hpp"

namespace iinv::sim {

/// The scenario keys' values that give PusherSteererSettings{} (keys the experiment does not read keep
/// ScenarioSettings' defaults).
ScenarioSettings pusher_steerer_scenario_defaults();
/// The experiment's settings from the keys it reads.
PusherSteererSettings pusher_steerer_settings(const ScenarioSettings& scenario);

/// `name` of `spec` on the experiment's defaults, or the defaults when `name` is empty; an unknown
/// scenario (located on the command line, with "did you mean") or a bad key: nullopt, its error printed
/// on stderr.
std::optional<PusherSteererSettings> load_pusher_steerer_settings(LoadedSpec& spec, const std::string& name);

}  // namespace iinv::sim
