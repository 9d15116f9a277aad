#include "sim/campaign/results_json.hpp"

#include <algorithm>
#include <sstream>

namespace iinv::sim {

nlohmann::json trial_json(const ReorientationOutcome& o) {
  std::uint64_t bits = 0;
  for (const auto& m : o.messages) bits += m.bits;
  nlohmann::json used = nlohmann::json::array();
  for (const auto& agent_used : o.resources_used) used.push_back(agent_used);
  return {{"trial", o.trial},
          {"converged", o.converged},
          {"reached_goal", o.reached_goal},
          {"programs_ended", o.programs_ended},
          {"time_to_goal_s", o.time_to_goal},
          {"end_time_s", o.end_time},
          {"dx_m", o.final_displacement.x},
          {"dy_m", o.final_displacement.y},
          {"rotation_rad", o.final_displacement.theta},
          {"floor_friction", o.floor_friction},
          {"contact_friction", o.contact_friction},
          {"messages", o.messages.size()},
          {"bits", bits},
          {"resources_used", used},
          {"behaviour_failures", o.behaviour_failures}};
}

nlohmann::json campaign_json_from_trials(const std::string& protocol, const std::string& scenario,
                                         const nlohmann::json& trials, const std::vector<std::string>& violations) {
  double time_sum = 0.0;
  std::uint64_t reached = 0, converged = 0;
  std::vector<std::uint64_t> non_converged;
  for (const auto& t : trials) {
    if (t.at("reached_goal").get<bool>()) {
      ++reached;
      time_sum += t.at("time_to_goal_s").get<double>();
    }
    if (t.at("converged").get<bool>()) ++converged;
    else non_converged.push_back(t.at("trial").get<std::uint64_t>());
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, trials.size()));
  nlohmann::json result{{"protocol", protocol},
                        {"scenario", scenario},
                        {"trials", trials},
                        {"summary",
                         {{"trial_count", trials.size()},
                          {"success_rate", static_cast<double>(reached) / n},
                          {"converged", converged},
                          {"non_converged_trials", non_converged},
                          {"mean_time_to_goal_s", reached ? time_sum / static_cast<double>(reached) : -1.0}}},
                        {"signature_violations", violations}};
  // Trial 0's resources stand for the protocol's (every trial is checked against the signature anyway).
  for (const auto& t : trials)
    if (t.at("trial").get<std::uint64_t>() == 0) result["resources_used_trial_0"] = t.at("resources_used");
  return result;
}

nlohmann::json campaign_json(const Campaign& campaign, const ScenarioSettings& settings) {
  nlohmann::json trials = nlohmann::json::array();
  for (const auto& o : campaign.outcomes) trials.push_back(trial_json(o));
  return campaign_json_from_trials(campaign.protocol, settings.name, trials, campaign.violations);
}

nlohmann::json settings_json(const ScenarioSettings& s) {
  return {{"scenario", s.name},
          {"trials", s.trials},
          {"seed", s.seed},
          {"object_length_m", s.object_length},
          {"object_width_m", s.object_width},
          {"symmetry", s.symmetry},
          {"compare", s.compare == CompareCoordinates::theta ? "theta" : "pose"},
          {"epsilon", s.epsilon},
          {"bootstrap_resamples", s.bootstrap_resamples},
          {"permutations", s.permutations},
          {"confidence", s.confidence},
          {"success_margin", s.success_margin},
          {"power", s.power},
          {"design_success", s.design_success},
          {"looks", s.looks}};
}

ScenarioSettings settings_from_json(const nlohmann::json& json) {
  ScenarioSettings s;
  s.name = json.at("scenario").get<std::string>();
  s.trials = json.at("trials").get<std::uint64_t>();
  s.seed = json.at("seed").get<std::uint64_t>();
  s.object_length = json.at("object_length_m").get<double>();
  s.object_width = json.at("object_width_m").get<double>();
  s.symmetry = json.at("symmetry").get<int>();
  s.compare = json.at("compare").get<std::string>() == "pose" ? CompareCoordinates::pose : CompareCoordinates::theta;
  s.epsilon = json.at("epsilon").get<double>();
  s.bootstrap_resamples = json.at("bootstrap_resamples").get<int>();
  s.permutations = json.at("permutations").get<int>();
  s.confidence = json.at("confidence").get<double>();
  s.success_margin = json.at("success_margin").get<double>();
  s.power = json.at("power").get<double>();
  s.design_success = json.at("design_success").get<double>();
  s.looks = json.at("looks").get<int>();
  return s;
}

SideOutcomes outcomes_from_trials(const nlohmann::json& trials) {
  SideOutcomes side;
  for (const auto& t : trials) {
    side.configurations.push_back(
        {t.at("dx_m").get<double>(), t.at("dy_m").get<double>(), t.at("rotation_rad").get<double>()});
    side.successes += t.at("reached_goal").get<bool>() ? 1 : 0;
  }
  return side;
}

nlohmann::json equivalence_json(const EquivalenceResult& r, const ScenarioSettings& settings) {
  nlohmann::json json{{"compare", settings.compare == CompareCoordinates::theta ? "theta" : "pose"},
                      {"epsilon", settings.epsilon},
                      {"trials_per_side", r.trials},
                      {"minimum_trials", r.minimum_trials},
                      {"looks", settings.looks},
                      {"look_confidence", equivalence_design(settings).look_confidence()},
                      {"robust_hausdorff", r.statistic},
                      {"interval", {r.interval.low, r.interval.high}},
                      {"configuration_verdict", verdict_name(r.configuration_verdict)},
                      {"success_margin", settings.success_margin},
                      {"success_difference_interval", {r.success_difference.low, r.success_difference.high}},
                      {"success_verdict", verdict_name(r.success_verdict)},
                      {"confidence", settings.confidence},
                      {"energy_distance", r.energy.statistic},
                      {"energy_p_value", r.energy.p_value},
                      {"verdict", verdict_name(r.verdict)}};
  if (r.verdict == Verdict::inconclusive) {
    json["trials_needed"] = r.trials_needed;
    json["reason"] = r.reason;
  }
  return json;
}

std::string equivalence_line(const std::string& lhs, const std::string& rhs, const EquivalenceResult& result,
                             const ScenarioSettings& settings) {
  std::ostringstream out;
  const double look = equivalence_design(settings).look_confidence();
  out << lhs << " ~ " << rhs << " (" << result.trials << " trials per side, minimum " << result.minimum_trials
      << "): success difference " << look * 100 << "% CI [" << result.success_difference.low << ", "
      << result.success_difference.high << "], margin " << settings.success_margin << "; robust Hausdorff "
      << result.statistic << ", " << look * 100 << "% CI [" << result.interval.low << ", " << result.interval.high
      << "], epsilon " << settings.epsilon << ", energy p = " << result.energy.p_value << ": "
      << verdict_name(result.verdict);
  if (result.verdict == Verdict::inconclusive)
    out << "\n  " << result.reason << ": about " << result.trials_needed
        << " trials per side would decide it (--trials " << result.trials_needed << ", or --trials auto)";
  return out.str();
}

int equivalence_exit_code(Verdict verdict, bool negated) {
  if (verdict == Verdict::inconclusive) return 3;
  return (verdict == Verdict::equivalent) != negated ? 0 : 1;
}

}  // namespace iinv::sim
