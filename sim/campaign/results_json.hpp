#pragma once
/// The JSON results of `iinv sim run` and `iinv sim equiv`. Every summary is computed from the per-trial
/// records alone, and the settings a comparison needs are written beside them, so that `iinv sim merge`
/// rebuilds from shard files exactly what one process would have written (the same bytes).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign.hpp"

namespace iinv::sim {

/// One trial's record: outcome, drawn frictions, messages, and the resources each agent used.
nlohmann::json trial_json(const ReorientationOutcome& outcome);

/// A protocol's results from its trial records (in trial order) and its signature violations.
nlohmann::json campaign_json_from_trials(const std::string& protocol, const std::string& scenario,
                                         const nlohmann::json& trials, const std::vector<std::string>& violations);

nlohmann::json campaign_json(const Campaign& campaign, const ScenarioSettings& settings);

/// The scenario values a run's results depend on beyond its trials: counts, seed and the comparison's.
nlohmann::json settings_json(const ScenarioSettings& settings);
/// The inverse of settings_json for the keys it writes (the rest keep their defaults).
ScenarioSettings settings_from_json(const nlohmann::json& json);

/// The compared outcomes of trial records: configurations (dx, dy, rotation) in their order, and successes.
SideOutcomes outcomes_from_trials(const nlohmann::json& trials);

nlohmann::json equivalence_json(const EquivalenceResult& result, const ScenarioSettings& settings);
/// "A ~ B: success ..; robust Hausdorff ..: verdict" and, when inconclusive, why and how many trials, for people.
std::string equivalence_line(const std::string& lhs, const std::string& rhs, const EquivalenceResult& result,
                             const ScenarioSettings& settings);
/// 0 when the verdict is as claimed (`negated`: claimed different), 1 when not, 3 when inconclusive.
int equivalence_exit_code(Verdict verdict, bool negated);

}  // namespace iinv::sim
