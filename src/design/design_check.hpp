#pragma once
/// `design` declarations decided by `iinv check` like claims (docs/design.md, "In iinv check"): each
/// declaration of a checked file run and judged, its outcome in the text, JSON and SARIF reports and in
/// the exit code.
#include <filesystem>
#include <ostream>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "design/front.hpp"
#include "driver/check.hpp"
#include "report/style.hpp"

namespace iinv::design {

struct CheckedDesign {
  const elab::Design* source = nullptr;
  DesignResult result;
};
/// Per program, in the order given.
using CheckedDesigns = std::vector<std::vector<CheckedDesign>>;

/// Decides the designs declared in a program's own files; a design of an imported file that is itself
/// among `checked_roots` is decided there, once (as claims are). A program with input errors decides none.
/// The results point into the program: decide once it will not move.
std::vector<CheckedDesign> decide_designs_of(const driver::CheckedProgram& p,
                                             const std::set<std::filesystem::path>& checked_roots,
                                             const prover::ProverOptions& options);

/// "as-written", "not-as-written", "unknown" (the budget ran out) or "input-error".
const char* design_outcome(const DesignResult& r);

/// The claims' exit code combined with the designs': input errors (2) first, then failures (1), then
/// unknowns (3).
int exit_code_with_designs(int claims_code, const CheckedDesigns& designs);

/// A program's designs as members of its file's entry in the JSON report (`designs`, only where there are
/// some), each with the declaration's location.
nlohmann::json report_members(const driver::CheckedProgram& p, const std::vector<CheckedDesign>& designs);
/// SARIF results for a program's designs that did not come out as written.
nlohmann::json sarif_results(const driver::CheckedProgram& p, const std::vector<CheckedDesign>& designs);
/// The SARIF rules those results name (none when no program has a design).
nlohmann::json sarif_rules(const CheckedDesigns& designs);
/// SARIF results of some design results; a null source has no location (a query from the command line).
nlohmann::json design_sarif_results(const diag::SourceManager& sources, const std::vector<const DesignResult*>& results,
                                    const std::vector<const elab::Design*>& declarations);

/// Each design as `iinv design` prints it (`only_problems`: those not as written), and the summary's addition
/// ("" when there are none).
void print_checked_designs(std::ostream& out, const driver::CheckedProgram& p,
                           const std::vector<CheckedDesign>& designs, const report::Style& style, bool verbose,
                           bool only_problems = false);
std::string designs_summary(const CheckedDesigns& designs);

}  // namespace iinv::design
