#pragma once
/// The comparison of two spec protocols by simulation (`iinv sim equiv`, `iinv sim check`): both sides'
/// campaigns under one scenario, either the scenario's trials at once or, sequentially (`--trials auto`,
/// docs/simulator.md "Sequential runs"), look after look until a look decides.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "sim/campaign/campaign.hpp"

namespace iinv::sim {

struct ComparisonOptions {
  CampaignOptions campaign;     ///< threads, shard and recording of both sides (progress comes from below)
  bool sequential = false;      ///< the looks of sequential_plan(settings), each adding trials to both sides
  ProgressFactory progress;     ///< for each side's campaign, named by its protocol
  std::ostream* log = nullptr;  ///< where each sequential look's line goes (none: nowhere)
};

struct Comparison {
  Campaign a, b;
  ScenarioSettings settings;  ///< trials: per side as run; looks: as planned
};

/// `lhs` against `rhs` (the right side's trials seeded independently). Both names are checked before any
/// trial runs; an unknown name or a side that cannot be simulated: nullopt, the errors in `diags`.
std::optional<Comparison> run_comparison(const LoadedSpec& spec, const std::string& lhs, const std::string& rhs,
                                         const ScenarioSettings& settings, const ComparisonOptions& options,
                                         diag::Diagnostics& diags, diag::Span lhs_span, diag::Span rhs_span);

}  // namespace iinv::sim
