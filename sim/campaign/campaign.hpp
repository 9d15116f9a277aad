#pragma once
/// A campaign: N seeded trials of one spec protocol under one scenario, on the thread pool, with each
/// trial checked against the protocol's static signature; and the equivalence of two campaigns.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostics.hpp"
#include "elab/model.hpp"
#include "frontend/program.hpp"
#include "sim/experiments/reorientation.hpp"
#include "sim/runner/trial_pool.hpp"
#include "sim/stats/equivalence_decision.hpp"

namespace iinv::sim {

/// A spec file loaded by the front end, without lints (a simulation reports only what stops it), with its
/// diagnostics (printed by the caller). `ok` when it has no errors.
struct LoadedSpec : frontend::Program {
  bool ok = false;
};
std::unique_ptr<LoadedSpec> load_spec(const std::string& path);

/// The scenario `name`'s settings, then `overrides` (a claim's), on top of `base` (an experiment's own
/// defaults); nullopt when the spec declares no such scenario. Elaboration checked every entry.
std::optional<ScenarioSettings> scenario_settings(const LoadedSpec& spec, const std::string& name,
                                                  const ScenarioOverrides& overrides = {},
                                                  const ScenarioSettings& base = {});

/// A progress callback for a campaign of `trials` trials named `what` (an empty one: no progress shown).
using ProgressFactory =
    std::function<std::function<void(std::uint64_t)>(std::uint64_t trials, const std::string& what)>;

struct CampaignOptions {
  unsigned threads = 1;
  Shard shard;
  std::function<void(std::uint64_t)> progress;
  double record_interval = 0.0;  ///< record trajectories of the first `recorded_trials` trials
  std::uint64_t recorded_trials = 0;
  std::uint64_t seed_offset = 0;  ///< 1 for the right side of a comparison: independent trials
  std::uint64_t first_trial = 0;  ///< run trials first_trial .. settings.trials - 1 (a sequential batch)
};

struct Campaign {
  std::string protocol;
  std::vector<ReorientationOutcome> outcomes;  ///< by trial index
  std::vector<std::string> violations;         ///< signature mismatches, "trial i: ..." (first trial's in full)
  std::uint64_t converged = 0, reached_goal = 0;
};

/// Binds and runs `protocol_name`; nullopt (with diagnostics) when it cannot be simulated.
std::optional<Campaign> run_campaign(const LoadedSpec& spec, const std::string& protocol_name,
                                     const ScenarioSettings& settings, const CampaignOptions& options,
                                     diag::Diagnostics& diags, diag::Span span);

/// The verdict's design from the scenario's keys.
EquivalenceDesign equivalence_design(const ScenarioSettings& settings);
/// The statistics and verdict of two sides' outcomes (docs/simulator.md, "Equivalence verdicts").
EquivalenceResult compare_outcomes(const SideOutcomes& a, const SideOutcomes& b, const ScenarioSettings& settings);
EquivalenceResult compare_campaigns(const Campaign& a, const Campaign& b, const ScenarioSettings& settings);

/// The outcomes compared: displacement (dx, dy) and rotation of the object from its start, and successes.
SideOutcomes side_outcomes(const Campaign& campaign);
/// `more`'s trials appended to `campaign`'s.
void append_trials(Campaign& campaign, const Campaign& more);

}  // namespace iinv::sim
