#include "sim/commands/spec_commands.hpp"

#include <unistd.h>

#include <iostream>

#include "sim/commands/campaign.hpp"
#include "sim/commands/command_io.hpp"
#include "sim/commands/named_inputs.hpp"
#include "sim/commands/report.hpp"
#include "sim/commands/results_json.hpp"
#include "sim/commands/results_merge.hpp"
#include "sim/commands/sequential_plan.hpp"
#include "sim/runner/ranks.hpp"

namespace iinv::sim {

namespace {

struct SpecOptions {
  std::vector<std::string> files;
  std::vector<std::string> names;
  std::string scenario;
  std::string output;
  std::string report_dir;
  unsigned threads = 1;
  std::string shard = "0/1";
  std::optional<std::uint64_t> seed;
  std::string trials;  ///< a count, or "auto" (sequential)
  std::optional<std::uint64_t> max_trials;
  bool sequential() const { return trials == "auto"; }
};

std::unique_ptr<LoadedSpec> load_or_fail(const SpecOptions& options) {
  if (options.files.size() != 1) {
    std::cerr << "error: give exactly one spec file with -f\n";
    throw CLI::RuntimeError(2);
  }
  auto spec = load_spec(options.files[0]);
  if (!spec->ok) {
    diag::print_all(std::cerr, spec->sources, spec->diags, isatty(STDERR_FILENO) != 0);
    throw CLI::RuntimeError(2);
  }
  return spec;
}

ScenarioSettings settings_or_fail(const LoadedSpec& spec, const std::string& scenario,
                                  const std::vector<ast::ScenarioEntry>& overrides, const SpecOptions& options,
                                  diag::Diagnostics& diags, diag::Span named) {
  if (!has_scenario(spec, scenario, named, diags)) {
    diag::print_all(std::cerr, spec.sources, diags, isatty(STDERR_FILENO) != 0);
    throw CLI::RuntimeError(2);
  }
  auto settings = scenario_settings(spec, scenario, overrides, diags);
  if (!settings) {
    diag::print_all(std::cerr, spec.sources, diags, isatty(STDERR_FILENO) != 0);
    throw CLI::RuntimeError(2);
  }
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
      std::cerr << "error: --trials " << options.trials
                << ": give a count 1..100000, or auto (add trials until "
                   "the verdict is decided)\n";
      throw CLI::RuntimeError(2);
    }
    settings->trials = trials;
  }
  return *settings;
}

// --report draws from every trial's record in this process.
Shard campaign_shard(const SpecOptions& options) {
  if (Ranks::world().distributed() && !options.report_dir.empty()) {
    std::cerr << "error: --report draws from every trial in one process: run it without mpirun\n";
    throw CLI::RuntimeError(2);
  }
  return trial_shard(options.shard);
}

Campaign campaign_or_fail(const LoadedSpec& spec, const std::string& protocol, const ScenarioSettings& settings,
                          const SpecOptions& options, diag::Diagnostics& diags, diag::Span span,
                          std::uint64_t seed_offset = 0, std::uint64_t first_trial = 0) {
  CampaignOptions campaign_options;
  campaign_options.seed_offset = seed_offset;
  campaign_options.first_trial = first_trial;
  campaign_options.threads = options.threads;
  campaign_options.shard = campaign_shard(options);
  campaign_options.progress = progress_line((settings.trials - first_trial) / campaign_options.shard.count, protocol);
  if (!options.report_dir.empty()) {
    campaign_options.record_interval = 0.25;
    campaign_options.recorded_trials = 1;
  }
  auto campaign = run_campaign(spec, protocol, settings, campaign_options, diags, span);
  if (!campaign) {
    diag::print_all(std::cerr, spec.sources, diags, isatty(STDERR_FILENO) != 0);
    throw CLI::RuntimeError(2);
  }
  return *campaign;
}

struct Comparison {
  Campaign a, b;
  ScenarioSettings settings;  ///< trials: per side as run; looks: as planned
};

// Both sides' campaigns: the scenario's trials, or with --trials auto the looks of the sequential plan,
// each adding the next trial indices to both sides, until a look decides.
Comparison run_comparison(const LoadedSpec& spec, const std::string& lhs, const std::string& rhs,
                          const ScenarioSettings& settings, const SpecOptions& options, diag::Diagnostics& diags,
                          diag::Span lhs_span, diag::Span rhs_span) {
  // Both names are checked before any trial runs.
  const bool lhs_known = find_protocol(spec, lhs, lhs_span, diags) != nullptr;
  const bool rhs_known = find_protocol(spec, rhs, rhs_span, diags) != nullptr;
  if (!lhs_known || !rhs_known) {
    diag::print_all(std::cerr, spec.sources, diags, isatty(STDERR_FILENO) != 0);
    throw CLI::RuntimeError(2);
  }
  if (!options.sequential())
    return {campaign_or_fail(spec, lhs, settings, options, diags, lhs_span),
            campaign_or_fail(spec, rhs, settings, options, diags, rhs_span, 1), settings};
  if (parse_shard(options.shard).count != 1 || Ranks::world().distributed()) {
    std::cerr << "error: --trials auto decides after each look from every trial so far: run it in one process "
                 "(-j N), without --shard or mpirun\n";
    throw CLI::RuntimeError(2);
  }
  const SequentialPlan plan = sequential_plan(settings);
  Comparison comparison{{}, {}, settings};
  comparison.settings.looks = plan.looks;
  std::uint64_t done = 0;
  for (std::size_t look = 0; look < plan.look_sizes.size(); ++look) {
    comparison.settings.trials = plan.look_sizes[look];
    const Campaign more_a = campaign_or_fail(spec, lhs, comparison.settings, options, diags, lhs_span, 0, done);
    const Campaign more_b = campaign_or_fail(spec, rhs, comparison.settings, options, diags, rhs_span, 1, done);
    append_trials(comparison.a, more_a);
    append_trials(comparison.b, more_b);
    comparison.a.protocol = lhs;
    comparison.b.protocol = rhs;
    done = comparison.settings.trials;
    const EquivalenceResult result = compare_campaigns(comparison.a, comparison.b, comparison.settings);
    std::cerr << "look " << look + 1 << " of at most " << plan.look_sizes.size() << " (confidence split over "
              << plan.looks << "): " << done << " trials per side: " << verdict_name(result.verdict) << "\n";
    if (result.verdict != Verdict::inconclusive) break;
  }
  return comparison;
}

void print_violations(const nlohmann::json& campaign) {
  const auto& violations = campaign.at("signature_violations");
  const std::string protocol = campaign.at("protocol").get<std::string>();
  for (std::size_t i = 0; i < violations.size() && i < 10; ++i)
    std::cerr << "error: " << protocol << ": " << violations[i].get<std::string>() << " [E0920]\n";
  if (violations.size() > 10) std::cerr << "note: " << violations.size() - 10 << " more signature violations\n";
}

struct TrialCounts {
  std::size_t trials = 0, reached = 0, converged = 0;
};
TrialCounts counts_of(const nlohmann::json& campaign) {
  TrialCounts c;
  for (const auto& t : campaign.at("trials")) {
    ++c.trials;
    c.reached += t.at("reached_goal").get<bool>() ? 1 : 0;
    c.converged += t.at("converged").get<bool>() ? 1 : 0;
  }
  return c;
}

void summary_line(const nlohmann::json& campaign) {
  const TrialCounts c = counts_of(campaign);
  std::cerr << campaign.at("protocol").get<std::string>() << ": " << c.reached << "/" << c.trials
            << " reached the goal, " << c.converged << " converged, " << c.trials - c.converged << " non-converged\n";
}

bool has_violations(const nlohmann::json& campaign) { return !campaign.at("signature_violations").empty(); }

int worst(int a, int b) {
  if (a == 1 || b == 1) return 1;
  if (a == 3 || b == 3) return 3;
  return std::max(a, b);
}

void add_spec_options(CLI::App* command, SpecOptions& options) {
  command->add_option("-f,--file", options.files, "spec file")->required()->expected(1)->allow_extra_args(false);
  command->add_option("-o,--output", options.output, "JSON results file (default: stdout)");
  command->add_option("--report", options.report_dir, "directory for pictures and an HTML page");
  command->add_option("-j,--jobs", options.threads, "threads")->check(CLI::Range(1U, 256U));
  command->add_option("--shard", options.shard, "run shard k/N of the trials");
  command->add_option("--seed", options.seed, "base seed (overrides the scenario's)");
  command->add_option(
      "--trials", options.trials,
      "trials per protocol (overrides the scenario's), or auto: add trials until the verdict is decided");
  command->add_option("--max-trials", options.max_trials, "--trials auto: trials per side at the last look")
      ->check(CLI::Range(1UL, 100000UL));
}

}  // namespace

void register_spec_commands(CLI::App& sim_app) {
  auto options = std::make_shared<SpecOptions>();

  auto* run = sim_app.add_subcommand("run", "run a spec protocol's scenario; fails if it uses undeclared resources");
  add_spec_options(run, *options);
  run->add_option("protocol", options->names, "protocol")->required()->expected(1);
  run->add_option("--scenario", options->scenario, "scenario name")->required();
  run->callback([options] {
    auto spec = load_or_fail(*options);
    const auto named = command_line_spans(
        *spec, {"iinv", "sim", "run", "-f", options->files[0], options->names[0], "--scenario", options->scenario});
    diag::Diagnostics diags;
    const ScenarioSettings settings = settings_or_fail(*spec, options->scenario, {}, *options, diags, named[7]);
    const Campaign campaign = campaign_or_fail(*spec, options->names[0], settings, *options, diags, named[5]);
    const nlohmann::json part{{"format", "iinv-sim-run"}, {"version", 1},
                              {"seed", settings.seed},    {"settings", settings_json(settings)},
                              {"shard", options->shard},  {"result", campaign_json(campaign, settings)}};
    const auto merged = results_to_write(part, options->shard);
    if (!merged) return finish(0);
    const nlohmann::json& json = merged->json;
    emit_json(json, options->output);
    if (!options->report_dir.empty()) write_report(options->report_dir, settings, {campaign}, {});
    summary_line(json.at("result"));
    print_violations(json.at("result"));
    finish(has_violations(json.at("result")) ? 1 : 0);
  });

  auto* equiv = sim_app.add_subcommand("equiv", "equivalence of two protocols by simulation (robust Hausdorff)");
  add_spec_options(equiv, *options);
  equiv->add_option("protocols", options->names, "two protocols")->required()->expected(2);
  equiv->add_option("--scenario", options->scenario, "scenario name")->required();
  equiv->callback([options] {
    auto spec = load_or_fail(*options);
    const auto named = command_line_spans(*spec, {"iinv", "sim", "equiv", "-f", options->files[0], options->names[0],
                                                  options->names[1], "--scenario", options->scenario});
    diag::Diagnostics diags;
    const ScenarioSettings settings = settings_or_fail(*spec, options->scenario, {}, *options, diags, named[8]);
    const Comparison comparison =
        run_comparison(*spec, options->names[0], options->names[1], settings, *options, diags, named[5], named[6]);
    const Campaign& a = comparison.a;
    const Campaign& b = comparison.b;
    const nlohmann::json part{
        {"format", "iinv-sim-equiv"}, {"version", 2},
        {"seed", settings.seed},      {"settings", settings_json(comparison.settings)},
        {"shard", options->shard},    {"results", {campaign_json(a, settings), campaign_json(b, settings)}}};
    // A shard alone names no verdict: it saw a part of the trials only (`iinv sim merge` gives it).
    const auto merged = results_to_write(part, options->shard);
    if (!merged) return finish(0);
    const nlohmann::json& json = merged->json;
    emit_json(json, options->output);
    if (!merged->summary.empty()) std::cerr << merged->summary << "\n";
    if (merged->verdict && !options->report_dir.empty())
      write_report(options->report_dir, comparison.settings, {a, b}, {compare_campaigns(a, b, comparison.settings)});
    const auto& results = json.at("results");
    for (const auto& side : results) summary_line(side);
    for (const auto& side : results) print_violations(side);
    finish(has_violations(results[0]) || has_violations(results[1]) ? 1 : merged->exit_code);
  });

  auto* check = sim_app.add_subcommand("check", "run every `claim A ~ B by simulation S` of a spec file");
  add_spec_options(check, *options);
  check->callback([options] {
    auto spec = load_or_fail(*options);
    if (parse_shard(options->shard).count != 1) {
      std::cerr << "error: sim check decides every claim and needs all of its trials: split a campaign with "
                   "`iinv sim equiv --shard k/N` and `iinv sim merge`, or run under mpirun\n";
      throw CLI::RuntimeError(2);
    }
    int code = 0;
    nlohmann::json claims = nlohmann::json::array();
    if (spec->model.simulation_claims.empty())
      std::cerr << "note: no simulation claims in " << options->files[0] << "\n";
    for (const auto& claim : spec->model.simulation_claims) {
      diag::Diagnostics diags;
      const ScenarioSettings settings = settings_or_fail(*spec, claim.scenario, claim.overrides, *options, diags,
                                                         name_span(spec->sources, claim.span, claim.scenario));
      const Comparison comparison = run_comparison(*spec, claim.lhs, claim.rhs, settings, *options, diags,
                                                   name_span(spec->sources, claim.span, claim.lhs),
                                                   name_span(spec->sources, claim.span, claim.rhs));
      const Campaign& a = comparison.a;
      const Campaign& b = comparison.b;
      const auto merged = results_to_write({{"format", "iinv-sim-equiv"},
                                            {"version", 2},
                                            {"seed", settings.seed},
                                            {"settings", settings_json(comparison.settings)},
                                            {"shard", options->shard},
                                            {"results", {campaign_json(a, settings), campaign_json(b, settings)}}},
                                           options->shard);
      if (!merged) continue;
      const nlohmann::json& json = merged->json;
      const auto& results = json.at("results");
      const auto& equivalence = json.at("equivalence");
      int claim_exit = equivalence_exit_code(*merged->verdict, claim.negated);
      if (has_violations(results[0]) || has_violations(results[1])) claim_exit = 1;
      code = worst(code, claim_exit);
      const char* outcome = claim_exit == 0 ? "holds" : claim_exit == 1 ? "FAILS" : "inconclusive";
      std::cout << diag::location(spec->sources, claim.span) << ": claim " << claim.text << ": " << outcome << "\n  "
                << merged->summary << "\n";
      for (const auto& side : results) print_violations(side);
      claims.push_back({{"claim", claim.text},
                        {"location", diag::location(spec->sources, claim.span)},
                        {"outcome", outcome},
                        {"equivalence", equivalence},
                        {"results", results}});
      if (!options->report_dir.empty()) {
        const std::string dir = options->report_dir + "/claim-" + std::to_string(claims.size());
        write_report(dir, comparison.settings, {a, b}, {compare_campaigns(a, b, comparison.settings)});
      }
    }
    if (Ranks::world().rank() == 0 && !options->output.empty())
      emit_json({{"format", "iinv-sim-check"}, {"version", 1}, {"claims", claims}}, options->output);
    finish(code);
  });
}

}  // namespace iinv::sim
