#pragma once
/// SARIF 2.1.0 renderings of checked programs, for CI annotations (GitHub code scanning and the like).
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/check.hpp"

namespace iinv::report {

nlohmann::json sarif_report(const std::vector<driver::CheckedProgram>& programs);

}  // namespace iinv::report
