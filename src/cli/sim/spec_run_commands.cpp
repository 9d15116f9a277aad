// `iinv sim run` (one spec protocol's scenario; fails if it uses undeclared resources) and `iinv sim equiv`
// (two protocols compared by simulation).
#include <iostream>
#include <memory>

#include "cli/sim/sim_io.hpp"
#include "cli/sim/spec_options.hpp"
#include "sim/campaign/named_inputs.hpp"
#include "sim/campaign/report.hpp"
#include "sim/campaign/results_json.hpp"
#include "sim/campaign/shards.hpp"

namespace iinv::cli {

namespace {

int run_protocol(const CommonOptions& o, const SpecOptions& options) {
  auto spec = load_spec_file(o);
  if (!spec) return 2;
  const auto named = sim::command_line_spans(
      *spec, {"iinv", "sim", "run", "-f", o.spec_files[0], options.names[0], "--scenario", options.scenario});
  diag::Diagnostics diags;
  const auto settings = scenario_with_overrides(*spec, options.scenario, {}, options, diags, named[7]);
  if (!settings) return 2;
  auto campaign_options = iinv::cli::campaign_options(options);
  if (!campaign_options) return 2;
  campaign_options->progress = progress_line(settings->trials / campaign_options->shard.count, options.names[0]);
  const auto campaign = sim::run_campaign(*spec, options.names[0], *settings, *campaign_options, diags, named[5]);
  if (!campaign) {
    print_diagnostics(*spec, diags);
    return 2;
  }
  const nlohmann::json part{{"format", "iinv-sim-run"}, {"version", 1},
                            {"seed", settings->seed},   {"settings", sim::settings_json(*settings)},
                            {"shard", options.shard},   {"result", sim::campaign_json(*campaign, *settings)}};
  const auto merged = sim::results_to_write(part, requested_shard(options.shard));
  if (merged && !merged->error.empty()) return input_error(merged->error);
  if (!merged) return finish(0);
  const nlohmann::json& json = merged->json;
  if (!emit_json(json, o.output)) return 2;
  if (!options.report_dir.empty()) sim::write_report(options.report_dir, *settings, {*campaign}, {});
  summary_line(json.at("result"));
  print_violations(json.at("result"));
  return finish(has_violations(json.at("result")) ? 1 : 0);
}

int compare_protocols(const CommonOptions& o, const SpecOptions& options) {
  auto spec = load_spec_file(o);
  if (!spec) return 2;
  const auto named = sim::command_line_spans(*spec, {"iinv", "sim", "equiv", "-f", o.spec_files[0], options.names[0],
                                                     options.names[1], "--scenario", options.scenario});
  diag::Diagnostics diags;
  const auto settings = scenario_with_overrides(*spec, options.scenario, {}, options, diags, named[8]);
  if (!settings) return 2;
  const auto comparison_options = iinv::cli::comparison_options(options);
  if (!comparison_options) return 2;
  const auto comparison = sim::run_comparison(*spec, options.names[0], options.names[1], *settings, *comparison_options,
                                              diags, named[5], named[6]);
  if (!comparison) {
    print_diagnostics(*spec, diags);
    return 2;
  }
  const sim::Campaign& a = comparison->a;
  const sim::Campaign& b = comparison->b;
  const nlohmann::json part{
      {"format", "iinv-sim-equiv"}, {"version", 2},
      {"seed", settings->seed},     {"settings", sim::settings_json(comparison->settings)},
      {"shard", options.shard},     {"results", {sim::campaign_json(a, *settings), sim::campaign_json(b, *settings)}}};
  // A shard alone names no verdict: it saw a part of the trials only (`iinv sim merge` gives it).
  const auto merged = sim::results_to_write(part, requested_shard(options.shard));
  if (merged && !merged->error.empty()) return input_error(merged->error);
  if (!merged) return finish(0);
  const nlohmann::json& json = merged->json;
  if (!emit_json(json, o.output)) return 2;
  if (!merged->summary.empty()) std::cerr << merged->summary << "\n";
  if (merged->verdict && !options.report_dir.empty())
    sim::write_report(options.report_dir, comparison->settings, {a, b},
                      {sim::compare_campaigns(a, b, comparison->settings)});
  const auto& results = json.at("results");
  for (const auto& side : results) summary_line(side);
  for (const auto& side : results) print_violations(side);
  return finish(has_violations(results[0]) || has_violations(results[1]) ? 1 : merged->exit_code);
}

}  // namespace

Action register_sim_run(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<SpecOptions>();
  CLI::App* run =
      sim_app.add_subcommand("run", "run a spec protocol's scenario; fails if it uses undeclared resources");
  add_spec_options(*run, o, *options);
  run->add_option("protocol", options->names, "protocol")->required()->expected(1);
  run->add_option("--scenario", options->scenario, "scenario name")->required();
  return [&o, options] { return run_protocol(o, *options); };
}

Action register_sim_equiv(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<SpecOptions>();
  CLI::App* equiv = sim_app.add_subcommand("equiv", "equivalence of two protocols by simulation (robust Hausdorff)");
  add_spec_options(*equiv, o, *options);
  equiv->add_option("protocols", options->names, "two protocols")->required()->expected(2);
  equiv->add_option("--scenario", options->scenario, "scenario name")->required();
  return [&o, options] { return compare_protocols(o, *options); };
}

}  // namespace iinv::cli
