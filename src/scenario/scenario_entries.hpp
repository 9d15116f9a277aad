#pragma once
/// Reads a spec's `scenario NAME { KEY VALUE; ... }` entries and a simulation claim's overrides into checked,
/// typed settings (elaboration's job: the simulator sees only ScenarioOverrides). Unknown keys, wrong units
/// and values out of range are located diagnostics, never exceptions.
#include <vector>

#include "ast/declarations.hpp"
#include "diag/diagnostics.hpp"
#include "scenario/scenario.hpp"

namespace iinv::sim {

/// Adds the checked entries of `entries` to `out`; every problem goes to `diags`, and an entry with one is
/// left out. `under` holds the entries that come first (a claim's scenario, under its overrides), so that
/// keys read together see them: an epsilon's unit follows `compare`. Returns false on any error.
bool lower_scenario_entries(const std::vector<ast::ScenarioEntry>& entries, diag::Diagnostics& diags,
                            ScenarioOverrides& out, const ScenarioOverrides* under = nullptr);

}  // namespace iinv::sim
