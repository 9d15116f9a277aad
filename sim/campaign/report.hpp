#pragma once
/// Pictures of campaigns (PLplot through src/plot) and one HTML page that shows them, written atomically.
#include <string>
#include <vector>

#include "sim/campaign/campaign.hpp"

namespace iinv::sim {

/// Writes into `directory`: trajectories with snapshots (the first recorded trial of each campaign),
/// final-configuration scatter, rotation histograms, rotation-versus-time curves, and index.html.
/// Problems are reported on stderr; a report that cannot be written does not change the verdict.
void write_report(const std::string& directory, const ScenarioSettings& settings,
                  const std::vector<Campaign>& campaigns, const std::vector<EquivalenceResult>& comparisons);

}  // namespace iinv::sim
