// `iinv sim arc` and `iinv sim scurve`: the paper's Pusher/Steerer campaigns, their JSON results and tables.
#include <iostream>
#include <memory>

#include "cli/sim/sim_io.hpp"
#include "sim/campaign/box_carriers.hpp"
#include "sim/campaign/pusher_steerer_campaigns.hpp"
#include "sim/campaign/pusher_steerer_scenario.hpp"
#include "sim/campaign/pusher_steerer_tables.hpp"
#include "sim/campaign/shards.hpp"

namespace iinv::cli {

namespace {

struct PusherSteererOptions {
  unsigned threads = 1;
  std::string shard = "0/1";
  std::uint64_t seed = 1;
  int runs = 5;
  std::string protocol = "pusher-steerer";
  std::string scenario;  // the spec's scenario with Pusher/Steerer's physical keys (empty: the defaults)
  double scurve_radius = 1.5;
  std::vector<double> scurve_box{0.51, 0.58, 3.0};  // w (along the travel) [m], face length l [m], mass [kg]
  std::string plot;                                 // arc: the table as a picture (.svg or .png)
};

void add_pusher_steerer_options(CLI::App& command, CommonOptions& o, PusherSteererOptions& options) {
  command.add_option("-o,--output", o.output, "JSON results file");
  command.add_option("-j,--jobs", options.threads, "threads")->check(CLI::Range(1U, 256U));
  add_shard_option(command, options.shard, "run shard k/N of the trials");
  command.add_option("--seed", options.seed, "base seed");
  command.add_option("--runs", options.runs, "runs per case")->check(CLI::Range(1, 100000));
  command.add_option("-f,--file", o.spec_files, "spec file (specs/cornell.iinv has the paper's pairs)")
      ->required()
      ->expected(1)
      ->allow_extra_args(false);
  command.add_option("--scenario", options.scenario,
                     "a scenario of the spec whose keys set the physics (traction, wheel-friction, robot-mass, ...; "
                     "docs/simulator.md)");
  command.add_option("protocol", options.protocol,
                     "two-agent protocol: agent 0 pushes, agent 1 steers (default pusher-steerer; "
                     "pusher-steerer-camel for the flat bumper)");
}

// The pair bound for simulation, its physics and this process's trials; nullopt after printing why.
struct Prepared {
  sim::BoxCarriers carriers;
  sim::PusherSteererSettings settings;
  sim::PusherSteererRuns runs;
};
std::optional<Prepared> prepare(const char* command, const CommonOptions& o, const PusherSteererOptions& options) {
  auto carriers = sim::load_box_carriers(command, o.spec_files.front(), options.protocol);
  if (!carriers) return std::nullopt;
  const auto settings = sim::load_pusher_steerer_settings(*carriers->spec, options.scenario);
  if (!settings) return std::nullopt;
  const auto shard = trial_shard(options.shard);
  if (!shard) return std::nullopt;
  sim::PusherSteererRuns runs{options.protocol, options.seed, options.runs, options.threads, *shard, progress_lines()};
  return Prepared{std::move(*carriers), *settings, std::move(runs)};
}

// The results this process writes, then the table when they went to a file; `code` on success.
int write_results(const nlohmann::json& part, const CommonOptions& o, const PusherSteererOptions& options,
                  std::string (*table)(const nlohmann::json&), const std::string& plot = "") {
  const auto merged = sim::results_to_write(part, requested_shard(options.shard));
  if (merged && !merged->error.empty()) return input_error(merged->error);
  if (!merged) return finish(0);
  if (!emit_json(merged->json, o.output)) return 2;
  if (!o.output.empty()) std::cout << table(merged->json);
  std::string error;
  if (!plot.empty() && !sim::write_arc_plot(merged->json, plot, error)) {
    std::cerr << "error: " << plot << ": " << error << "\n";
    return finish(2);
  }
  return finish(0);
}

std::string arc_text(const nlohmann::json& results) { return sim::format_table(sim::arc_table(results)); }
std::string scurve_text(const nlohmann::json& results) { return sim::format_table(sim::scurve_table(results)); }

}  // namespace

Action register_sim_arc(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<PusherSteererOptions>();
  CLI::App* arc =
      sim_app.add_subcommand("arc", "Pusher/Steerer arc endurance: 3 boxes x 4 radii, degrees before control is lost");
  add_pusher_steerer_options(*arc, o, *options);
  arc->add_option("--plot", options->plot, "draw the table and degrees against radius to FILE (.svg, .png)");
  return [&o, options] {
    const auto run = prepare("arc", o, *options);
    if (!run) return 2;
    return write_results(sim::arc_campaign(run->carriers.binding, run->settings, run->runs), o, *options, arc_text,
                         options->plot);
  };
}

Action register_sim_scurve(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<PusherSteererOptions>();
  CLI::App* scurve = sim_app.add_subcommand("scurve", "S-curve with contact-mode restriction (modes 3-13, 4-12, 5-11)");
  add_pusher_steerer_options(*scurve, o, *options);
  scurve->add_option("--radius", options->scurve_radius, "semicircle radius [m]");
  scurve
      ->add_option("--box", options->scurve_box,
                   "the box: W L M = depth along the travel [m], face length [m], mass [kg] (the paper's: "
                   "0.51 0.58 3, 0.35 0.23 2, 0.33 0.58 4)")
      ->expected(3)
      ->check(CLI::Range(0.05, 10.0));
  return [&o, options] {
    const auto run = prepare("scurve", o, *options);
    if (!run) return 2;
    const sim::ArcBox box{options->scurve_box[0], options->scurve_box[1], options->scurve_box[2]};
    return write_results(
        sim::scurve_campaign(run->carriers.binding, run->settings, run->runs, box, options->scurve_radius), o, *options,
        scurve_text);
  };
}

}  // namespace iinv::cli
