#include "cli/sim/spec_options.hpp"

#include <iostream>

#include "cli/sim/sim_io.hpp"
#include "sim/campaign/named_inputs.hpp"
#include "sim/runner/ranks.hpp"

namespace iinv::cli {

void add_spec_options(CLI::App& command, CommonOptions& o, SpecOptions& options) {
  command.add_option("-f,--file", o.spec_files, "spec file")->required()->expected(1)->allow_extra_args(false);
  command.add_option("-o,--output", o.output, "JSON results file (default: stdout)");
  command.add_option("--report", options.report_dir, "directory for pictures and an HTML page");
  command.add_option("-j,--jobs", options.threads, "threads")->check(CLI::Range(1U, 256U));
  add_shard_option(command, options.shard, "run shard k/N of the trials");
  command.add_option("--seed", options.seed, "base seed (overrides the scenario's)");
  command.add_option(
      "--trials", options.trials,
      "trials per protocol (overrides the scenario's), or auto: add trials until the verdict is decided");
  command.add_option("--max-trials", options.max_trials, "--trials auto: trials per side at the last look")
      ->check(CLI::Range(1UL, 100000UL));
}

std::unique_ptr<sim::LoadedSpec> load_spec_file(const CommonOptions& o) {
  if (o.spec_files.size() != 1) {
    input_error("give exactly one spec file with -f");
    return nullptr;
  }
  auto spec = sim::load_spec(o.spec_files[0]);
  if (!spec->ok) {
    print_diagnostics(*spec, spec->diags);
    return nullptr;
  }
  return spec;
}

std::optional<sim::ScenarioSettings> scenario_with_overrides(const sim::LoadedSpec& spec, const std::string& name,
                                                             const sim::ScenarioOverrides& overrides,
                                                             const SpecOptions& options, diag::Diagnostics& diags,
                                                             diag::Span named) {
  if (!sim::has_scenario(spec, name, named, diags)) {
    print_diagnostics(spec, diags);
    return std::nullopt;
  }
  auto settings = sim::scenario_settings(spec, name, overrides);
  if (options.seed) settings->seed = *options.seed;
  if (options.max_trials) settings->max_trials = *options.max_trials;
  if (!options.trials.empty() && !options.sequential()) {
    std::uint64_t trials = 0;
    try {
      std::size_t used = 0;
      trials = std::stoull(options.trials, &used);
      if (used != options.trials.size()) trials = 0;
    } catch (const std::exception&) {
      trials = 0;
    }
    if (trials < 1 || trials > 100000) {
      input_error("--trials " + options.trials +
                  ": give a count 1..100000, or auto (add trials until the verdict is decided)");
      return std::nullopt;
    }
    settings->trials = trials;
  }
  return settings;
}

std::optional<sim::CampaignOptions> campaign_options(const SpecOptions& options) {
  // --report draws from every trial's record in this process.
  if (sim::Ranks::world().distributed() && !options.report_dir.empty()) {
    input_error("--report draws from every trial in one process: run it without mpirun");
    return std::nullopt;
  }
  const auto shard = trial_shard(options.shard);
  if (!shard) return std::nullopt;
  sim::CampaignOptions campaign;
  campaign.threads = options.threads;
  campaign.shard = *shard;
  if (!options.report_dir.empty()) {
    campaign.record_interval = 0.25;
    campaign.recorded_trials = 1;
  }
  return campaign;
}

std::optional<sim::ComparisonOptions> comparison_options(const SpecOptions& options) {
  if (options.sequential() && (requested_shard(options.shard).count != 1 || sim::Ranks::world().distributed())) {
    input_error(
        "--trials auto decides after each look from every trial so far: run it in one process (-j N), "
        "without --shard or mpirun");
    return std::nullopt;
  }
  const auto campaign = campaign_options(options);
  if (!campaign) return std::nullopt;
  return sim::ComparisonOptions{*campaign, options.sequential(), progress_lines(), &std::cerr};
}

void summary_line(const nlohmann::json& campaign) {
  std::size_t trials = 0, reached = 0, converged = 0;
  for (const auto& t : campaign.at("trials")) {
    ++trials;
    reached += t.at("reached_goal").get<bool>() ? 1 : 0;
    converged += t.at("converged").get<bool>() ? 1 : 0;
  }
  std::cerr << campaign.at("protocol").get<std::string>() << ": " << reached << "/" << trials << " reached the goal, "
            << converged << " converged, " << trials - converged << " non-converged\n";
}

void print_violations(const nlohmann::json& campaign) {
  const auto& violations = campaign.at("signature_violations");
  const std::string protocol = campaign.at("protocol").get<std::string>();
  for (std::size_t i = 0; i < violations.size() && i < 10; ++i)
    std::cerr << "error: " << protocol << ": " << violations[i].get<std::string>() << " [E0920]\n";
  if (violations.size() > 10) std::cerr << "note: " << violations.size() - 10 << " more signature violations\n";
}

bool has_violations(const nlohmann::json& campaign) { return !campaign.at("signature_violations").empty(); }

}  // namespace iinv::cli
