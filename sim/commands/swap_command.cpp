#include "sim/commands/swap_command.hpp"

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "sim/commands/box_carriers.hpp"
#include "sim/commands/command_io.hpp"
#include "sim/commands/pusher_steerer_tables.hpp"
#include "sim/experiments/back_and_fill.hpp"
#include "sim/physics/random.hpp"

namespace iinv::sim {

namespace {

struct SwapOptions {
  std::string file, protocol, output, shard = "0/1";
  unsigned threads = 1;
  std::uint64_t seed = 1;
  int runs = 5;
  int legs = 4;
  double leg_time = 6.0;
};

nlohmann::json leg_json(const Leg& leg) {
  return {{"start_x_m", leg.start_x},
          {"end_x_m", leg.end_x},
          {"moved_m", leg.end_x - leg.start_x},
          {"end_theta_rad", leg.end_theta}};
}

// One row per run: how far each leg moved the box along the travel axis (+ forward, - back).
std::string swap_table(const nlohmann::json& json) {
  std::vector<std::vector<std::string>> rows{{"run", "legs moved [m] (+ forward, - back)", "lost", "messages"}};
  for (const auto& trial : json.at("trials")) {
    std::string legs;
    for (const auto& leg : trial.at("legs")) legs += fmt::format("{:+.2f} ", leg.at("moved_m").get<double>());
    rows.push_back({std::to_string(trial.at("trial").get<std::uint64_t>()), legs,
                    trial.at("lost_control").get<bool>() ? "yes" : "no",
                    std::to_string(trial.at("messages").get<std::uint64_t>())});
  }
  return format_table(rows);
}

void run_swap(const SwapOptions& options) {
  const BoxCarriers carriers = load_box_carriers("swap", options.file, options.protocol);
  BackAndFillSettings settings;
  settings.legs = options.legs;
  settings.leg_time = options.leg_time;
  const auto total = static_cast<std::uint64_t>(options.runs);
  const auto results = run_trials<BackAndFillResult>(
      total, options.threads, trial_shard(options.shard),
      [&](std::uint64_t trial) {
        return run_back_and_fill_trial(carriers.binding, carriers.signature, settings, trial_seed(options.seed, trial));
      },
      progress_line(total, "swap"));
  nlohmann::json json{{"format", "iinv-sim-swap"},      {"version", 1},         {"protocol", options.protocol},
                      {"seed", options.seed},           {"runs", options.runs}, {"legs", options.legs},
                      {"leg_time_s", options.leg_time}, {"trial_count", total}, {"trials", nlohmann::json::array()}};
  bool violations = false;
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
    for (const auto& v : result.signature_violations) std::cerr << "error: run " << trial << ": " << v << " [E0920]\n";
    violations = violations || !result.signature_violations.empty();
  }
  const auto merged = results_to_write(json, options.shard);
  if (!merged) return finish(0);
  emit_json(merged->json, options.output);
  if (!options.output.empty()) std::cout << swap_table(merged->json);
  finish(violations ? 1 : 0);
}

}  // namespace

void register_swap_command(CLI::App& sim_app) {
  auto options = std::make_shared<SwapOptions>();
  auto* swap = sim_app.add_subcommand("swap",
                                      "role swapping (back-and-fill): a two-agent protocol carries a box "
                                      "forward and back on its clocks");
  swap->add_option("-f,--file", options->file, "spec file")->required();
  swap->add_option("protocol", options->protocol, "the two-agent protocol (agent 0 in front, agent 1 behind)")
      ->required();
  swap->add_option("-o,--output", options->output, "JSON results file");
  swap->add_option("-j,--jobs", options->threads, "threads")->check(CLI::Range(1U, 256U));
  swap->add_option("--shard", options->shard, "run shard k/N of the runs");
  swap->add_option("--seed", options->seed, "base seed");
  swap->add_option("--runs", options->runs, "runs")->check(CLI::Range(1, 100000));
  swap->add_option("--legs", options->legs, "legs per run")->check(CLI::Range(1, 1000));
  swap->add_option("--leg-time", options->leg_time, "seconds per leg (the programs' leg-over? schedule)")
      ->check(CLI::Range(0.5, 600.0));
  swap->callback([options] { run_swap(*options); });
}

}  // namespace iinv::sim
