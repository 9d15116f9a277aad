#pragma once
/// Machine-readable results (schemas/report.schema.json); with `render_machine_report`, also SARIF.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/check.hpp"

namespace iinv::report {

inline constexpr int report_version = 1;

nlohmann::json direction_json(const calc::ResourceTable& resources, const prover::DirectionResult& d);
/// One claim's entry in the JSON report: its statement, place, verdict, outcome, the kernel's word and both
/// directions (what the claim's evidence says, so render it before the evidence is released).
nlohmann::json claim_json(const driver::CheckedProgram& p, const driver::CheckedClaim& c);
/// A claim's outcome as reports name it: as-written, not-as-written, unknown or kernel-rejected.
std::string claim_outcome(const prover::ClaimResult& r);
/// A span as `{file, line, column, end_line, end_column}`, the location every JSON report uses.
nlohmann::json position(const diag::SourceManager& sources, diag::Span span);
nlohmann::json diagnostic_json(const diag::SourceManager& sources, const diag::Diagnostic& d);

/// `json` or `sarif` renderings of checked programs, ready to write; empty for any other format. A front end
/// that decides many claims streams them through MachineReportWriter instead.
std::string render_machine_report(const std::string& format, const std::vector<driver::CheckedProgram>& programs);

}  // namespace iinv::report
