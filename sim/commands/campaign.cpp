#include "sim/commands/campaign.hpp"

#include <cmath>

#include "calculus/signature.hpp"
#include "elab/elaborate.hpp"
#include "elab/loader.hpp"
#include "sim/experiments/signature_check.hpp"
#include "sim/physics/random.hpp"

namespace iinv::sim {

std::unique_ptr<LoadedSpec> load_spec(const std::string& path) {
  auto spec = std::make_unique<LoadedSpec>();
  const elab::LoadedProgram program = elab::load_program(path, spec->sources, spec->diags);
  if (!spec->diags.has_errors()) spec->model = elab::elaborate(program, spec->diags);
  spec->ok = !spec->diags.has_errors();
  return spec;
}

std::optional<ScenarioSettings> scenario_settings(const LoadedSpec& spec, const std::string& name,
                                                  const std::vector<ast::ScenarioEntry>& overrides,
                                                  diag::Diagnostics& diags) {
  const elab::Scenario* scenario = spec.model.scenario(name);
  if (!scenario) return std::nullopt;
  ScenarioSettings settings;
  settings.name = name;
  bool ok = apply_scenario_entries(settings, scenario->entries, diags);
  ok = apply_scenario_entries(settings, overrides, diags) && ok;
  if (!ok) return std::nullopt;
  return settings;
}

std::optional<Campaign> run_campaign(const LoadedSpec& spec, const std::string& protocol_name,
                                     const ScenarioSettings& settings, const CampaignOptions& options,
                                     diag::Diagnostics& diags, diag::Span span) {
  const calc::Protocol* protocol = spec.model.protocol(protocol_name);
  if (!protocol) {
    std::vector<std::string> names;
    for (const auto& p : spec.model.protocols) names.push_back(p.name);
    diags.error(span, "E0910", "no protocol named '" + protocol_name + "'");
    return std::nullopt;
  }
  const BehaviourRegistry registry = standard_behaviours();
  auto binding = bind_protocol(*protocol, spec.model.skills, spec.model.resources, registry, diags, span);
  if (!binding) return std::nullopt;
  const calc::Signature signature = calc::signature(spec.model.resources, spec.model.skills, *protocol);
  Campaign campaign;
  campaign.protocol = protocol_name;
  ScenarioSettings own = settings;
  own.seed += options.seed_offset;
  if (auto it = settings.goal_for.find(protocol_name); it != settings.goal_for.end()) own.goal = it->second;
  const auto results = run_trials<ReorientationOutcome>(
      settings.trials, options.threads, options.shard,
      [&](std::uint64_t trial) {
        const double interval = trial < options.recorded_trials ? options.record_interval : 0.0;
        return run_reorientation_trial(*binding, own, trial, registry, interval);
      },
      options.progress);
  for (const auto& [trial, outcome] : results) {
    for (const auto& violation : check_run_against_signature(*binding, signature, outcome))
      campaign.violations.push_back("trial " + std::to_string(trial) + ": " + violation);
    campaign.converged += outcome.converged ? 1 : 0;
    campaign.reached_goal += outcome.reached_goal ? 1 : 0;
    campaign.outcomes.push_back(outcome);
  }
  return campaign;
}

std::vector<Configuration> final_configurations(const Campaign& campaign) {
  std::vector<Configuration> result;
  for (const auto& outcome : campaign.outcomes) result.push_back(outcome.final_displacement);
  return result;
}

EquivalenceResult compare_configurations(const std::vector<Configuration>& xs, const std::vector<Configuration>& ys,
                                         const ScenarioSettings& settings) {
  const double rho = std::sqrt((settings.object_length * settings.object_length +
                                settings.object_width * settings.object_width) / 12.0);
  const Metric metric = settings.compare == CompareCoordinates::theta ? theta_metric(settings.symmetry)
                                                                      : pose_metric(rho, settings.symmetry);
  EquivalenceResult result;
  result.statistic = robust_hausdorff(xs, ys, metric);
  result.interval = bootstrap_hausdorff_interval(xs, ys, metric, splitmix64(settings.seed ^ 0xB007ULL),
                                                 settings.bootstrap_resamples, settings.confidence);
  result.energy = energy_permutation_test(xs, ys, metric, splitmix64(settings.seed ^ 0xE4E5ULL), settings.permutations);
  result.verdict = equivalence_verdict(result.interval, settings.epsilon);
  return result;
}

EquivalenceResult compare_campaigns(const Campaign& a, const Campaign& b, const ScenarioSettings& settings) {
  return compare_configurations(final_configurations(a), final_configurations(b), settings);
}

}  // namespace iinv::sim
