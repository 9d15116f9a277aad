// `iinv sim swap -f SPEC PROTOCOL`: role swapping (back-and-fill) runs of a two-agent spec protocol.
#include <iostream>
#include <memory>

#include "cli/sim/sim_io.hpp"
#include "sim/campaign/shards.hpp"
#include "sim/campaign/swap_campaign.hpp"

namespace iinv::cli {

namespace {

struct SwapOptions {
  std::string protocol, shard = "0/1";
  unsigned threads = 1;
  std::uint64_t seed = 1;
  int runs = 5;
  int legs = 4;
  double leg_time = 6.0;
};

int run_swap(const CommonOptions& o, const SwapOptions& options) {
  const auto carriers = sim::load_box_carriers("swap", o.spec_files.front(), options.protocol);
  if (!carriers) return 2;
  const auto shard = trial_shard(options.shard);
  if (!shard) return 2;
  const sim::SwapRuns runs{options.protocol, options.seed,    options.runs, options.legs,
                           options.leg_time, options.threads, *shard,       progress_lines()};
  const nlohmann::json json = sim::swap_campaign(*carriers, runs);
  bool violations = false;
  for (const auto& trial : json.at("trials")) {
    for (const auto& v : trial.at("signature_violations"))
      std::cerr << "error: run " << trial.at("trial").get<std::uint64_t>() << ": " << v.get<std::string>()
                << " [E0920]\n";
    violations = violations || !trial.at("signature_violations").empty();
  }
  const auto merged = sim::results_to_write(json, requested_shard(options.shard));
  if (merged && !merged->error.empty()) return input_error(merged->error);
  if (!merged) return finish(0);
  if (!emit_json(merged->json, o.output)) return 2;
  if (!o.output.empty()) std::cout << sim::swap_table(merged->json);
  return finish(violations ? 1 : 0);
}

}  // namespace

Action register_sim_swap(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<SwapOptions>();
  CLI::App* swap = sim_app.add_subcommand("swap",
                                          "role swapping (back-and-fill): a two-agent protocol carries a box "
                                          "forward and back on its clocks");
  swap->add_option("-f,--file", o.spec_files, "spec file")->required()->expected(1)->allow_extra_args(false);
  swap->add_option("protocol", options->protocol, "the two-agent protocol (agent 0 in front, agent 1 behind)")
      ->required();
  swap->add_option("-o,--output", o.output, "JSON results file");
  swap->add_option("-j,--jobs", options->threads, "threads")->check(CLI::Range(1U, 256U));
  add_shard_option(*swap, options->shard, "run shard k/N of the runs");
  swap->add_option("--seed", options->seed, "base seed");
  swap->add_option("--runs", options->runs, "runs")->check(CLI::Range(1, 100000));
  swap->add_option("--legs", options->legs, "legs per run")->check(CLI::Range(1, 1000));
  swap->add_option("--leg-time", options->leg_time, "seconds per leg (the programs' leg-over? schedule)")
      ->check(CLI::Range(0.5, 600.0));
  return [&o, options] { return run_swap(o, *options); };
}

}  // namespace iinv::cli
