#include "sim/sim_commands.hpp"

#include "sim/commands/pusher_steerer_tables.hpp"

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/commands/box_carriers.hpp"
#include "sim/commands/command_io.hpp"
#include "sim/commands/push_command.hpp"
#include "sim/commands/pusher_steerer_scenario.hpp"
#include "sim/commands/results_merge.hpp"
#include "sim/commands/spec_commands.hpp"
#include "sim/commands/swap_command.hpp"
#include "sim/experiments/pusher_steerer.hpp"
#include "sim/physics/random.hpp"
#include "sim/runner/trial_pool.hpp"
#include "sim/stats/equivalence.hpp"

namespace iinv::sim {

namespace {

struct CommonOptions {
  std::string output;
  unsigned threads = 1;
  std::string shard = "0/1";
  std::uint64_t seed = 1;
  int runs = 5;
  std::string file;
  std::string protocol = "pusher-steerer";
  double scurve_radius = 1.5;
  std::vector<double> scurve_box{0.51, 0.58, 3.0};  ///< w (along the travel) [m], face length l [m], mass [kg]
  std::string plot;                                 ///< arc: the table as a picture (.svg or .png)
  std::string scenario;  ///< the spec's scenario with Pusher/Steerer's physical keys (empty: the defaults)
};

void add_common(CLI::App* command, CommonOptions& options) {
  command->add_option("-o,--output", options.output, "JSON results file");
  command->add_option("-j,--jobs", options.threads, "threads")->check(CLI::Range(1U, 256U));
  command->add_option("--shard", options.shard, "run shard k/N of the trials");
  command->add_option("--seed", options.seed, "base seed");
  command->add_option("--runs", options.runs, "runs per case")->check(CLI::Range(1, 100000));
  command->add_option("-f,--file", options.file, "spec file (specs/cornell.iinv has the paper's pairs)")->required();
  command->add_option("--scenario", options.scenario,
                      "a scenario of the spec whose keys set the physics (traction, wheel-friction, robot-mass, ...; "
                      "docs/simulator.md)");
  command->add_option("protocol", options.protocol,
                      "two-agent protocol: agent 0 pushes, agent 1 steers (default pusher-steerer; "
                      "pusher-steerer-camel for the flat bumper)");
}

nlohmann::json arc_campaign(const CommonOptions& options) {
  const BoxCarriers carriers = load_box_carriers("arc", options.file, options.protocol);
  const PusherSteererSettings settings = load_pusher_steerer_settings(*carriers.spec, options.scenario);
  const auto boxes = paper_arc_boxes();
  const auto radii = paper_arc_radii();
  const std::uint64_t per_case = static_cast<std::uint64_t>(options.runs);
  const std::uint64_t total = boxes.size() * radii.size() * per_case;
  const auto results = run_trials<ArcResult>(
      total, options.threads, trial_shard(options.shard),
      [&](std::uint64_t trial) {
        const std::uint64_t case_index = trial / per_case;
        return run_arc_trial(carriers.binding, settings, boxes[case_index / radii.size()],
                             radii[case_index % radii.size()], trial_seed(options.seed, trial));
      },
      progress_line(total, "arc"));
  nlohmann::json json{{"format", "iinv-sim-arc"},
                      {"version", 1},
                      {"seed", options.seed},
                      {"runs", options.runs},
                      {"protocol", options.protocol},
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
                              {"pusher_spin_s", result.pusher_spin_time},
                              {"simulated_s", result.simulated_time}});
  }
  return json;
}

}  // namespace

void register_sim_commands(CLI::App& sim_app) {
  sim_app.require_subcommand(1);
  auto options = std::make_shared<CommonOptions>();

  auto* arc =
      sim_app.add_subcommand("arc", "Pusher/Steerer arc endurance: 3 boxes x 4 radii, degrees before control is lost");
  add_common(arc, *options);
  arc->add_option("--plot", options->plot, "draw the table and degrees against radius to FILE (.svg, .png)");
  arc->callback([options] {
    const auto merged = results_to_write(arc_campaign(*options), options->shard);
    if (!merged) return finish(0);
    emit_json(merged->json, options->output);
    if (!options->output.empty()) std::cout << format_table(arc_table(merged->json));
    std::string error;
    if (!options->plot.empty() && !write_arc_plot(merged->json, options->plot, error)) {
      std::cerr << "error: " << options->plot << ": " << error << "\n";
      finish(2);
    }
    finish(0);
  });

  auto* scurve = sim_app.add_subcommand("scurve", "S-curve with contact-mode restriction (modes 3-13, 4-12, 5-11)");
  add_common(scurve, *options);
  scurve->add_option("--radius", options->scurve_radius, "semicircle radius [m]");
  scurve
      ->add_option("--box", options->scurve_box,
                   "the box: W L M = depth along the travel [m], face length [m], mass [kg] (the paper's: "
                   "0.51 0.58 3, 0.35 0.23 2, 0.33 0.58 4)")
      ->expected(3)
      ->check(CLI::Range(0.05, 10.0));
  scurve->callback([options] {
    const BoxCarriers carriers = load_box_carriers("scurve", options->file, options->protocol);
    const PusherSteererSettings settings = load_pusher_steerer_settings(*carriers.spec, options->scenario);
    const int ranges[3][2] = {{3, 13}, {4, 12}, {5, 11}};
    const std::uint64_t total = 3 * static_cast<std::uint64_t>(options->runs);
    const double radius = options->scurve_radius;
    const ArcBox box{options->scurve_box[0], options->scurve_box[1], options->scurve_box[2]};
    const auto results = run_trials<SCurveResult>(
        total, options->threads, trial_shard(options->shard),
        [&](std::uint64_t trial) {
          const auto& range = ranges[trial / static_cast<std::uint64_t>(options->runs)];
          return run_scurve_trial(carriers.binding, settings, box, radius, range[0], range[1],
                                  trial_seed(options->seed, trial));
        },
        progress_line(total, "scurve"));
    nlohmann::json json{{"format", "iinv-sim-scurve"},
                        {"version", 1},
                        {"seed", options->seed},
                        {"runs", options->runs},
                        {"protocol", options->protocol},
                        {"radius_m", radius},
                        {"box_w_m", box.w},
                        {"box_l_m", box.l},
                        {"box_mass_kg", box.mass},
                        {"trial_count", total},
                        {"trials", nlohmann::json::array()}};
    for (const auto& [trial, result] : results) {
      const auto& range = ranges[trial / static_cast<std::uint64_t>(options->runs)];
      json["trials"].push_back({{"trial", trial},
                                {"modes", std::to_string(range[0]) + "-" + std::to_string(range[1])},
                                {"completed", result.completed},
                                {"distance_m", result.distance},
                                {"achieved_radius_m", result.achieved_radius},
                                {"outside_band_fraction", result.outside_band},
                                {"widest_mode_offset", result.widest_mode_offset}});
    }
    const auto merged = results_to_write(json, options->shard);
    if (!merged) return finish(0);
    emit_json(merged->json, options->output);
    if (!options->output.empty()) std::cout << format_table(scurve_table(merged->json));
    finish(0);
  });

  auto* merge = sim_app.add_subcommand("merge", "merge the JSON results of shards into the single-run result");
  auto inputs = std::make_shared<std::vector<std::string>>();
  merge->add_option("inputs", *inputs, "shard result files")->required();
  merge->add_option("-o,--output", options->output, "JSON results file");
  merge->callback([options, inputs] {
    std::vector<ResultsPart> parts;
    for (const auto& path : *inputs) parts.push_back({path, read_json_file(path)});
    const MergedResults merged = merge_results(parts);
    if (!merged.error.empty()) {
      std::cerr << "error: " << merged.error << "\n";
      throw CLI::RuntimeError(2);
    }
    emit_json(merged.json, options->output);
    if (!merged.summary.empty()) std::cerr << merged.summary << "\n";
    if (merged.exit_code != 0) throw CLI::RuntimeError(merged.exit_code);
  });

  register_spec_commands(sim_app);
  register_swap_command(sim_app);
  register_push_command(sim_app);
}

}  // namespace iinv::sim
