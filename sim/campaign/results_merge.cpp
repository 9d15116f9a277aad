#include "sim/campaign/results_merge.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "sim/campaign/results_json.hpp"
#include "sim/runner/ranks.hpp"

namespace iinv::sim {

namespace {

// Everything but the trials and what is computed from them: it must be the same in every shard.
nlohmann::json header_of(const nlohmann::json& json) {
  nlohmann::json header = json;
  for (const char* key : {"trials", "shard", "result", "results", "equivalence"}) header.erase(key);
  return header;
}

std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b.at(key) != value) return key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key;
  return "";
}

struct Failure {
  std::string message;
};

// The trial records of every part, by index; a trial in two parts, or one missing, is an error.
nlohmann::json merged_trials(const std::vector<const nlohmann::json*>& lists, const std::vector<ResultsPart>& parts,
                             std::uint64_t expected) {
  std::vector<std::pair<std::uint64_t, const nlohmann::json*>> trials;
  std::set<std::uint64_t> seen;
  for (std::size_t p = 0; p < lists.size(); ++p)
    for (const auto& trial : *lists[p]) {
      const auto index = trial.at("trial").get<std::uint64_t>();
      if (!seen.insert(index).second)
        throw Failure{fmt::format("{}: trial {} is also in another part: merge each shard once", parts[p].path, index)};
      trials.emplace_back(index, &trial);
    }
  std::sort(trials.begin(), trials.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::uint64_t> missing;
  for (std::uint64_t i = 0; i < expected && missing.size() < 5; ++i)
    if (!seen.count(i)) missing.push_back(i);
  if (!missing.empty() || trials.size() != expected)
    throw Failure{fmt::format("{} of {} trials present{}{}: give the results of every shard k/N, k = 0..N-1",
                              trials.size(), expected, missing.empty() ? "" : ", missing trial ",
                              missing.empty() ? "" : fmt::format("{}", fmt::join(missing, ", ")))};
  nlohmann::json result = nlohmann::json::array();
  for (const auto& [index, trial] : trials) result.push_back(*trial);
  return result;
}

std::uint64_t violation_trial(const std::string& violation) {
  // "trial N: ...", as run_campaign writes them.
  return std::stoull(violation.substr(violation.find(' ') + 1));
}

// One protocol's results (at `where` in each part: /result, or /results/0 and /results/1) merged and
// summarised again.
nlohmann::json merged_campaign(const std::vector<ResultsPart>& parts, const nlohmann::json::json_pointer& where,
                               const ScenarioSettings& settings) {
  auto campaign_of = [&](const ResultsPart& part) -> const nlohmann::json& { return part.json.at(where); };
  const std::string protocol = campaign_of(parts.front()).at("protocol").get<std::string>();
  std::vector<const nlohmann::json*> lists;
  std::vector<std::string> violations;
  for (const auto& part : parts) {
    const nlohmann::json& campaign = campaign_of(part);
    if (campaign.at("protocol").get<std::string>() != protocol)
      throw Failure{fmt::format("{}: protocol {} where {} has {}: merge the shards of one run", part.path,
                                campaign.at("protocol").get<std::string>(), parts.front().path, protocol)};
    lists.push_back(&campaign.at("trials"));
    for (const auto& v : campaign.at("signature_violations")) violations.push_back(v.get<std::string>());
  }
  std::stable_sort(violations.begin(), violations.end(),
                   [](const auto& a, const auto& b) { return violation_trial(a) < violation_trial(b); });
  return campaign_json_from_trials(protocol, settings.name, merged_trials(lists, parts, settings.trials), violations);
}

MergedResults merge_checked(const std::vector<ResultsPart>& parts) {
  const nlohmann::json& first = parts.front().json;
  const std::string format = first.at("format").get<std::string>();
  const nlohmann::json header = header_of(first);
  for (const auto& part : parts) {
    const std::string part_format = part.json.at("format").get<std::string>();
    if (part_format != format)
      throw Failure{fmt::format("{}: format {} where {} is {}: merge the shards of one run", part.path, part_format,
                                parts.front().path, format)};
    const nlohmann::json part_header = header_of(part.json);
    if (part_header != header)
      throw Failure{fmt::format("{}: '{}' differs from {}'s: the shards come from different runs", part.path,
                                first_difference(header, part_header), parts.front().path)};
  }
  MergedResults merged;
  merged.json = header;
  if (format == "iinv-sim-arc" || format == "iinv-sim-scurve" || format == "iinv-sim-swap") {
    std::vector<const nlohmann::json*> lists;
    for (const auto& part : parts) lists.push_back(&part.json.at("trials"));
    merged.json["trials"] = merged_trials(lists, parts, header.at("trial_count").get<std::uint64_t>());
    return merged;
  }
  if (format != "iinv-sim-run" && format != "iinv-sim-equiv")
    throw Failure{fmt::format("{}: format '{}' is not one iinv sim merges (run, equiv, arc, scurve, swap)",
                              parts.front().path, format)};
  const ScenarioSettings settings = settings_from_json(header.at("settings"));
  merged.json["shard"] = "0/1";
  if (format == "iinv-sim-run") {
    merged.json["result"] = merged_campaign(parts, nlohmann::json::json_pointer("/result"), settings);
    return merged;
  }
  const nlohmann::json a = merged_campaign(parts, nlohmann::json::json_pointer("/results/0"), settings);
  const nlohmann::json b = merged_campaign(parts, nlohmann::json::json_pointer("/results/1"), settings);
  const EquivalenceResult result =
      compare_outcomes(outcomes_from_trials(a.at("trials")), outcomes_from_trials(b.at("trials")), settings);
  merged.json["results"] = {a, b};
  merged.json["equivalence"] = equivalence_json(result, settings);
  merged.exit_code = equivalence_exit_code(result.verdict, false);
  merged.verdict = result.verdict;
  merged.summary =
      equivalence_line(a.at("protocol").get<std::string>(), b.at("protocol").get<std::string>(), result, settings);
  return merged;
}

MergedResults refusal(std::string reason) {
  MergedResults refused;
  refused.error = std::move(reason);
  refused.exit_code = 2;
  return refused;
}

}  // namespace

MergedResults merge_results(const std::vector<ResultsPart>& parts) {
  if (parts.empty()) return refusal("no results to merge: give the JSON files of the shards");
  try {
    return merge_checked(parts);
  } catch (const Failure& failure) {
    return refusal(failure.message);
  } catch (const std::exception& error) {
    return refusal(
        fmt::format("not an iinv sim results file ({}): give the -o files of `iinv sim` runs", error.what()));
  }
}

std::optional<MergedResults> combine_ranks(const nlohmann::json& part) {
  const Ranks& ranks = Ranks::world();
  const std::vector<std::string> texts = ranks.gather(part.dump());
  if (ranks.rank() != 0) return std::nullopt;
  std::vector<ResultsPart> parts;
  for (std::size_t k = 0; k < texts.size(); ++k)
    parts.push_back({"rank " + std::to_string(k), nlohmann::json::parse(texts[k])});
  return merge_results(parts);
}

}  // namespace iinv::sim
