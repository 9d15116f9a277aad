#include "sim/campaign/campaign.hpp"

#include <algorithm>
#include <cmath>

#include "calculus/signature.hpp"
#include "sim/campaign/named_inputs.hpp"
#include "sim/experiments/signature_check.hpp"

namespace iinv::sim {

std::unique_ptr<LoadedSpec> load_spec(const std::string& path) {
  auto spec = std::make_unique<LoadedSpec>();
  frontend::LoadOptions options;
  options.lint = false;
  static_cast<frontend::Program&>(*spec) = frontend::load(path, options);
  spec->ok = !spec->input_errors();
  return spec;
}

std::optional<ScenarioSettings> scenario_settings(const LoadedSpec& spec, const std::string& name,
                                                  const ScenarioOverrides& overrides, const ScenarioSettings& base) {
  const elab::Scenario* scenario = spec.model.scenario(name);
  if (!scenario) return std::nullopt;
  ScenarioSettings settings = base;
  settings.name = name;
  scenario->settings.apply_to(settings);
  overrides.apply_to(settings);
  return settings;
}

std::optional<Campaign> run_campaign(const LoadedSpec& spec, const std::string& protocol_name,
                                     const ScenarioSettings& settings, const CampaignOptions& options,
                                     diag::Diagnostics& diags, diag::Span span) {
  const calc::Protocol* protocol = find_protocol(spec, protocol_name, span, diags);
  if (!protocol) return std::nullopt;
  const BehaviourRegistry registry = standard_behaviours();
  auto binding =
      bind_protocol(*protocol, spec.model.skills, spec.model.resources, registry, diags, span, spec.model.skill_spans);
  if (!binding) return std::nullopt;
  const calc::Signature signature = calc::signature(spec.model.resources, spec.model.skills, *protocol);
  Campaign campaign;
  campaign.protocol = protocol_name;
  ScenarioSettings own = settings;
  own.seed += options.seed_offset;
  if (auto it = settings.goal_for.find(protocol_name); it != settings.goal_for.end()) own.goal = it->second;
  const std::uint64_t first = std::min(options.first_trial, settings.trials);
  const auto results = run_trials<ReorientationOutcome>(
      settings.trials - first, options.threads, options.shard,
      [&](std::uint64_t batch_index) {
        const std::uint64_t trial = first + batch_index;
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

SideOutcomes side_outcomes(const Campaign& campaign) {
  SideOutcomes side;
  for (const auto& outcome : campaign.outcomes) side.configurations.push_back(outcome.final_displacement);
  side.successes = campaign.reached_goal;
  return side;
}

void append_trials(Campaign& campaign, const Campaign& more) {
  campaign.outcomes.insert(campaign.outcomes.end(), more.outcomes.begin(), more.outcomes.end());
  campaign.violations.insert(campaign.violations.end(), more.violations.begin(), more.violations.end());
  campaign.converged += more.converged;
  campaign.reached_goal += more.reached_goal;
}

EquivalenceDesign equivalence_design(const ScenarioSettings& settings) {
  EquivalenceDesign design;
  design.epsilon = settings.epsilon;
  design.success_margin = settings.success_margin;
  design.confidence = settings.confidence;
  design.looks = settings.looks;
  design.power = settings.power;
  design.design_success = settings.design_success;
  design.bootstrap_resamples = settings.bootstrap_resamples;
  design.permutations = settings.permutations;
  design.seed = settings.seed;
  return design;
}

EquivalenceResult compare_outcomes(const SideOutcomes& a, const SideOutcomes& b, const ScenarioSettings& settings) {
  const double rho = std::sqrt(
      (settings.object_length * settings.object_length + settings.object_width * settings.object_width) / 12.0);
  const Metric metric = settings.compare == CompareCoordinates::theta ? theta_metric(settings.symmetry)
                                                                      : pose_metric(rho, settings.symmetry);
  return decide_equivalence(a, b, metric, equivalence_design(settings));
}

EquivalenceResult compare_campaigns(const Campaign& a, const Campaign& b, const ScenarioSettings& settings) {
  return compare_outcomes(side_outcomes(a), side_outcomes(b), settings);
}

}  // namespace iinv::sim
