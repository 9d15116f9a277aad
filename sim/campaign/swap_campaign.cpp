#include "sim/campaign/swap_campaign.hpp"

#include <fmt/format.h>

#include "sim/campaign/pusher_steerer_tables.hpp"
#include "sim/experiments/back_and_fill.hpp"
#include "sim/physics/random.hpp"
#include "sim/runner/trial_pool.hpp"

namespace iinv::sim {

namespace {

nlohmann::json leg_json(const Leg& leg) {
  return {{"start_x_m", leg.start_x},
          {"end_x_m", leg.end_x},
          {"moved_m", leg.end_x - leg.start_x},
          {"end_theta_rad", leg.end_theta}};
}

}  // namespace

nlohmann::json swap_campaign(const BoxCarriers& carriers, const SwapRuns& runs) {
  BackAndFillSettings settings;
  settings.legs = runs.legs;
  settings.leg_time = runs.leg_time;
  const auto total = static_cast<std::uint64_t>(runs.runs);
  const auto results = run_trials<BackAndFillResult>(
      total, runs.threads, runs.shard,
      [&](std::uint64_t trial) {
        return run_back_and_fill_trial(carriers.binding, carriers.signature, settings, trial_seed(runs.seed, trial));
      },
      runs.progress ? runs.progress(total, "swap") : std::function<void(std::uint64_t)>{});
  nlohmann::json json{{"format", "iinv-sim-swap"},   {"version", 1},         {"protocol", runs.protocol},
                      {"seed", runs.seed},           {"runs", runs.runs},    {"legs", runs.legs},
                      {"leg_time_s", runs.leg_time}, {"trial_count", total}, {"trials", nlohmann::json::array()}};
  for (const auto& [trial, result] : results) {
    nlohmann::json legs = nlohmann::json::array();
    for (const auto& leg : result.legs) legs.push_back(leg_json(leg));
    nlohmann::json used = nlohmann::json::array();
    for (const auto& agent_used : result.record.resources_used) used.push_back(agent_used);
    json["trials"].push_back({{"trial", trial},
                              {"legs", legs},
                              {"lost_control", result.lost_control},
                              {"simulated_s", result.simulated_time},
                              {"messages", result.record.messages.size()},
                              {"resources_used", used},
                              {"signature_violations", result.signature_violations}});
  }
  return json;
}

std::string swap_table(const nlohmann::json& results) {
  std::vector<std::vector<std::string>> rows{{"run", "legs moved [m] (+ forward, - back)", "lost", "messages"}};
  for (const auto& trial : results.at("trials")) {
    std::string legs;
    for (const auto& leg : trial.at("legs")) legs += fmt::format("{:+.2f} ", leg.at("moved_m").get<double>());
    rows.push_back({std::to_string(trial.at("trial").get<std::uint64_t>()), legs,
                    trial.at("lost_control").get<bool>() ? "yes" : "no",
                    std::to_string(trial.at("messages").get<std::uint64_t>())});
  }
  return format_table(rows);
}

}  // namespace iinv::sim
