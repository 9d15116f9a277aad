#include "sim/campaign/comparison.hpp"

#include "sim/campaign/named_inputs.hpp"
#include "sim/campaign/sequential_plan.hpp"

namespace iinv::sim {

namespace {

// Trials first_trial .. settings.trials - 1 of one side; seed_offset 1 makes the right side independent.
std::optional<Campaign> one_side(const LoadedSpec& spec, const std::string& protocol, const ScenarioSettings& settings,
                                 const ComparisonOptions& options, diag::Diagnostics& diags, diag::Span span,
                                 std::uint64_t seed_offset, std::uint64_t first_trial) {
  CampaignOptions campaign_options = options.campaign;
  campaign_options.seed_offset = seed_offset;
  campaign_options.first_trial = first_trial;
  if (options.progress)
    campaign_options.progress =
        options.progress((settings.trials - first_trial) / campaign_options.shard.count, protocol);
  return run_campaign(spec, protocol, settings, campaign_options, diags, span);
}

}  // namespace

std::optional<Comparison> run_comparison(const LoadedSpec& spec, const std::string& lhs, const std::string& rhs,
                                         const ScenarioSettings& settings, const ComparisonOptions& options,
                                         diag::Diagnostics& diags, diag::Span lhs_span, diag::Span rhs_span) {
  const bool lhs_known = find_protocol(spec, lhs, lhs_span, diags) != nullptr;
  const bool rhs_known = find_protocol(spec, rhs, rhs_span, diags) != nullptr;
  if (!lhs_known || !rhs_known) return std::nullopt;
  if (!options.sequential) {
    auto a = one_side(spec, lhs, settings, options, diags, lhs_span, 0, 0);
    if (!a) return std::nullopt;
    auto b = one_side(spec, rhs, settings, options, diags, rhs_span, 1, 0);
    if (!b) return std::nullopt;
    return Comparison{std::move(*a), std::move(*b), settings};
  }
  const SequentialPlan plan = sequential_plan(settings);
  Comparison comparison{{}, {}, settings};
  comparison.settings.looks = plan.looks;
  std::uint64_t done = 0;
  for (std::size_t look = 0; look < plan.look_sizes.size(); ++look) {
    comparison.settings.trials = plan.look_sizes[look];
    const auto more_a = one_side(spec, lhs, comparison.settings, options, diags, lhs_span, 0, done);
    if (!more_a) return std::nullopt;
    const auto more_b = one_side(spec, rhs, comparison.settings, options, diags, rhs_span, 1, done);
    if (!more_b) return std::nullopt;
    append_trials(comparison.a, *more_a);
    append_trials(comparison.b, *more_b);
    comparison.a.protocol = lhs;
    comparison.b.protocol = rhs;
    done = comparison.settings.trials;
    const EquivalenceResult result = compare_campaigns(comparison.a, comparison.b, comparison.settings);
    if (options.log)
      *options.log << "look " << look + 1 << " of at most " << plan.look_sizes.size() << " (confidence split over "
                   << plan.looks << "): " << done << " trials per side: " << verdict_name(result.verdict) << "\n";
    if (result.verdict != Verdict::inconclusive) break;
  }
  return comparison;
}

}  // namespace iinv::sim
