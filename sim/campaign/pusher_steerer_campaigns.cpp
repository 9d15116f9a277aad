#include "sim/campaign/pusher_steerer_campaigns.hpp"

#include "sim/physics/random.hpp"
#include "sim/runner/trial_pool.hpp"

namespace iinv::sim {

namespace {

std::function<void(std::uint64_t)> progress_of(const PusherSteererRuns& runs, std::uint64_t total, const char* what) {
  return runs.progress ? runs.progress(total, what) : std::function<void(std::uint64_t)>{};
}

}  // namespace

nlohmann::json arc_campaign(const ProtocolBinding& binding, const PusherSteererSettings& settings,
                            const PusherSteererRuns& runs) {
  const auto boxes = paper_arc_boxes();
  const auto radii = paper_arc_radii();
  const std::uint64_t per_case = static_cast<std::uint64_t>(runs.runs);
  const std::uint64_t total = boxes.size() * radii.size() * per_case;
  const auto results = run_trials<ArcResult>(
      total, runs.threads, runs.shard,
      [&](std::uint64_t trial) {
        const std::uint64_t case_index = trial / per_case;
        return run_arc_trial(binding, settings, boxes[case_index / radii.size()], radii[case_index % radii.size()],
                             trial_seed(runs.seed, trial));
      },
      progress_of(runs, total, "arc"));
  nlohmann::json json{{"format", "iinv-sim-arc"},
                      {"version", 1},
                      {"seed", runs.seed},
                      {"runs", runs.runs},
                      {"protocol", runs.protocol},
                      {"trial_count", total},
                      {"trials", nlohmann::json::array()}};
  for (const auto& [trial, result] : results) {
    const std::uint64_t case_index = trial / per_case;
    const ArcBox& box = boxes[case_index / radii.size()];
    json["trials"].push_back({{"trial", trial},
                              {"box_w_m", box.w},
                              {"box_l_m", box.l},
                              {"box_mass_kg", box.mass},
                              {"radius_m", radii[case_index % radii.size()]},
                              {"degrees", result.degrees},
                              {"capped", result.capped},
                              {"ending", arc_ending_name(result.ending)},
                              {"steerer_radius_error_m", result.steerer_radius_error},
                              {"steerer_side_slip_m", result.steerer_side_slip},
                              {"steerer_drift_m", result.steerer_drift},
                              {"steerer_mean_slip_angle_deg", degrees(result.steerer_mean_slip_angle)},
                              {"pusher_spin_s", result.pusher_spin_time},
                              {"simulated_s", result.simulated_time}});
  }
  return json;
}

nlohmann::json scurve_campaign(const ProtocolBinding& binding, const PusherSteererSettings& settings,
                               const PusherSteererRuns& runs, const ArcBox& box, double radius) {
  const int ranges[3][2] = {{3, 13}, {4, 12}, {5, 11}};
  const std::uint64_t per_range = static_cast<std::uint64_t>(runs.runs);
  const std::uint64_t total = 3 * per_range;
  const auto results = run_trials<SCurveResult>(
      total, runs.threads, runs.shard,
      [&](std::uint64_t trial) {
        const auto& range = ranges[trial / per_range];
        return run_scurve_trial(binding, settings, box, radius, range[0], range[1], trial_seed(runs.seed, trial));
      },
      progress_of(runs, total, "scurve"));
  nlohmann::json json{{"format", "iinv-sim-scurve"},
                      {"version", 1},
                      {"seed", runs.seed},
                      {"runs", runs.runs},
                      {"protocol", runs.protocol},
                      {"radius_m", radius},
                      {"box_w_m", box.w},
                      {"box_l_m", box.l},
                      {"box_mass_kg", box.mass},
                      {"trial_count", total},
                      {"trials", nlohmann::json::array()}};
  for (const auto& [trial, result] : results) {
    const auto& range = ranges[trial / per_range];
    json["trials"].push_back({{"trial", trial},
                              {"modes", std::to_string(range[0]) + "-" + std::to_string(range[1])},
                              {"completed", result.completed},
                              {"distance_m", result.distance},
                              {"achieved_radius_m", result.achieved_radius},
                              {"outside_band_fraction", result.outside_band},
                              {"widest_mode_offset", result.widest_mode_offset}});
  }
  return json;
}

}  // namespace iinv::sim
