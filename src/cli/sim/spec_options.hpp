#pragma once
/// What `iinv sim run`, `equiv` and `check` (simulations driven by a spec file's scenarios) take beyond the
/// common options (whose -f and -o they share), and the steps they share: the spec loaded, a scenario's
/// settings with the command line's overrides, the campaigns' options; each prints its errors.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "sim/campaign/campaign.hpp"
#include "sim/campaign/comparison.hpp"

namespace iinv::cli {

struct SpecOptions {
  std::vector<std::string> names;  // the protocols (run: one, equiv: two)
  std::string scenario;
  std::string report_dir;
  unsigned threads = 1;
  std::string shard = "0/1";
  std::optional<std::uint64_t> seed;
  std::string trials;  // a count, or "auto" (sequential)
  std::optional<std::uint64_t> max_trials;
  bool sequential() const { return trials == "auto"; }
};

/// -f (one spec), -o, --report, -j, --shard, --seed, --trials, --max-trials.
void add_spec_options(CLI::App& command, CommonOptions& o, SpecOptions& options);

/// The one spec file of -f, elaborated; nullopt after printing why.
std::unique_ptr<sim::LoadedSpec> load_spec_file(const CommonOptions& o);

/// The scenario `name` (located at `named`) with `overrides` and then --seed, --trials, --max-trials applied;
/// nullopt after printing `diags` (which the caller's later steps add to) or why.
std::optional<sim::ScenarioSettings> scenario_with_overrides(const sim::LoadedSpec& spec, const std::string& name,
                                                             const sim::ScenarioOverrides& overrides,
                                                             const SpecOptions& options, diag::Diagnostics& diags,
                                                             diag::Span named);

/// The campaigns' threads, shard and recording (--report records the first trial); nullopt after printing why.
std::optional<sim::CampaignOptions> campaign_options(const SpecOptions& options);
/// Both sides' options for a comparison; --trials auto needs one process. Nullopt after printing why.
std::optional<sim::ComparisonOptions> comparison_options(const SpecOptions& options);

/// A campaign's results: "P: r/n reached the goal, ..." on stderr, then its signature violations (E0920).
void summary_line(const nlohmann::json& campaign);
void print_violations(const nlohmann::json& campaign);
bool has_violations(const nlohmann::json& campaign);

}  // namespace iinv::cli
