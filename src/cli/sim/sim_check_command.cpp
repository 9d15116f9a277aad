// `iinv sim check`: every `claim A ~ B by simulation S` of a spec file, decided by simulation.
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli/sim/sim_io.hpp"
#include "cli/sim/spec_options.hpp"
#include "sim/campaign/named_inputs.hpp"
#include "sim/campaign/report.hpp"
#include "sim/campaign/results_json.hpp"
#include "sim/campaign/shards.hpp"
#include "sim/runner/ranks.hpp"

namespace iinv::cli {

namespace {

// The worse of two exit codes: a failure over an inconclusive verdict over success.
int worst(int a, int b) {
  if (a == 1 || b == 1) return 1;
  if (a == 3 || b == 3) return 3;
  return std::max(a, b);
}

int check_claims(const CommonOptions& o, const SpecOptions& options) {
  auto spec = load_spec_file(o);
  if (!spec) return 2;
  if (requested_shard(options.shard).count != 1) {
    return input_error(
        "sim check decides every claim and needs all of its trials: split a campaign with "
        "`iinv sim equiv --shard k/N` and `iinv sim merge`, or run under mpirun");
  }
  int code = 0;
  nlohmann::json claims = nlohmann::json::array();
  if (spec->model.simulation_claims.empty()) std::cerr << "note: no simulation claims in " << o.spec_files[0] << "\n";
  for (const auto& claim : spec->model.simulation_claims) {
    diag::Diagnostics diags;
    const auto settings = scenario_with_overrides(*spec, claim.scenario, claim.overrides, options, diags,
                                                  sim::name_span(*spec->sources, claim.span, claim.scenario));
    if (!settings) return 2;
    const auto comparison_options = iinv::cli::comparison_options(options);
    if (!comparison_options) return 2;
    const auto comparison = sim::run_comparison(*spec, claim.lhs, claim.rhs, *settings, *comparison_options, diags,
                                                sim::name_span(*spec->sources, claim.span, claim.lhs),
                                                sim::name_span(*spec->sources, claim.span, claim.rhs));
    if (!comparison) {
      print_diagnostics(*spec, diags);
      return 2;
    }
    const sim::Campaign& a = comparison->a;
    const sim::Campaign& b = comparison->b;
    const auto merged =
        sim::results_to_write({{"format", "iinv-sim-equiv"},
                               {"version", 2},
                               {"seed", settings->seed},
                               {"settings", sim::settings_json(comparison->settings)},
                               {"shard", options.shard},
                               {"results", {sim::campaign_json(a, *settings), sim::campaign_json(b, *settings)}}},
                              requested_shard(options.shard));
    if (merged && !merged->error.empty()) return input_error(merged->error);
    if (!merged) continue;
    const nlohmann::json& json = merged->json;
    const auto& results = json.at("results");
    const auto& equivalence = json.at("equivalence");
    int claim_exit = sim::equivalence_exit_code(*merged->verdict, claim.negated);
    if (has_violations(results[0]) || has_violations(results[1])) claim_exit = 1;
    code = worst(code, claim_exit);
    const char* outcome = claim_exit == 0 ? "holds" : claim_exit == 1 ? "FAILS" : "inconclusive";
    std::cout << diag::location(*spec->sources, claim.span) << ": claim " << claim.text << ": " << outcome << "\n  "
              << merged->summary << "\n";
    for (const auto& side : results) print_violations(side);
    claims.push_back({{"claim", claim.text},
                      {"location", diag::location(*spec->sources, claim.span)},
                      {"outcome", outcome},
                      {"equivalence", equivalence},
                      {"results", results}});
    if (!options.report_dir.empty()) {
      const std::string dir = options.report_dir + "/claim-" + std::to_string(claims.size());
      sim::write_report(dir, comparison->settings, {a, b}, {sim::compare_campaigns(a, b, comparison->settings)});
    }
  }
  if (sim::Ranks::world().rank() == 0 && !o.output.empty() &&
      !emit_json({{"format", "iinv-sim-check"}, {"version", 1}, {"claims", claims}}, o.output))
    return 2;
  return finish(code);
}

}  // namespace

Action register_sim_check(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<SpecOptions>();
  CLI::App* check = sim_app.add_subcommand("check", "run every `claim A ~ B by simulation S` of a spec file");
  add_spec_options(*check, o, *options);
  return [&o, options] { return check_claims(o, *options); };
}

}  // namespace iinv::cli
