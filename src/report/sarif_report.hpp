#pragma once
/// SARIF 2.1.0 renderings of checked programs, for CI annotations (GitHub code scanning and the like).
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/check.hpp"

namespace iinv::report {

/// A SARIF result located at `d`'s span.
nlohmann::json sarif_diagnostic_result(const diag::SourceManager& sources, const diag::Diagnostic& d);
/// A SARIF result for a claim that does not come out as written or is unknown; none for one as written.
std::optional<nlohmann::json> sarif_claim_result(const driver::CheckedProgram& p, const driver::CheckedClaim& c);
/// The `physicalLocation` list of a result at a position as `report::position` gives it.
nlohmann::json sarif_locations(const nlohmann::json& position);
/// The rules every claim result names.
nlohmann::json sarif_claim_rules();

}  // namespace iinv::report
