// SARIF 2.1.0 for code-scanning services: each diagnostic, and each claim that does not come out as written
// (or is unknown), as a result located at its span, so CI annotates the spec line.
#include "report/sarif_report.hpp"

#include "report/json_report.hpp"
#include "report/proof_text.hpp"

namespace iinv::report {

using nlohmann::json;

json sarif_locations(const json& pos) {
  // Code-scanning services resolve URIs against the repository root: drop a leading "./".
  std::string uri = pos["file"].get<std::string>();
  if (uri.rfind("./", 0) == 0) uri = uri.substr(2);
  const json region = {{"startLine", pos["line"]},
                       {"startColumn", pos["column"]},
                       {"endLine", pos.value("end_line", pos["line"])},
                       {"endColumn", pos.value("end_column", pos["column"])}};
  return json::array({{{"physicalLocation", {{"artifactLocation", {{"uri", uri}}}, {"region", region}}}}});
}

json sarif_diagnostic_result(const diag::SourceManager& sources, const diag::Diagnostic& d) {
  return {{"ruleId", d.code.empty() ? "iinv" : d.code},
          {"level", d.severity == diag::Severity::error ? "error" : "warning"},
          {"message", {{"text", d.message + (d.help ? " (" + *d.help + ")" : "")}}},
          {"locations", sarif_locations(position(sources, d.span))}};
}

std::optional<json> sarif_claim_result(const driver::CheckedProgram& p, const driver::CheckedClaim& c) {
  const std::string o = claim_outcome(c.result);
  if (o == "as-written") return std::nullopt;
  std::string text = "claim " + c.source->text + ": ";
  text += o == "unknown"           ? "unknown (search budget ran out)"
          : o == "kernel-rejected" ? "the kernel rejected the certificate"
                                   : std::string("does not come out as written: the relation ") +
                                         (c.result.verdict == prover::Verdict::holds ? "holds" : "is refuted");
  for (const prover::DirectionResult& d : c.result.directions) {
    text += "; " + d.from->name + " <= " + d.to->name + " needs R* = " + format_least(p.model.resources, d.least) +
            ", k* = " + std::to_string(d.channels.unmatched_bits);
  }
  return json{{"ruleId", o == "unknown" ? "claim-unknown" : "claim-fails"},
              {"level", o == "unknown" ? "warning" : "error"},
              {"message", {{"text", text}}},
              {"locations", sarif_locations(position(*p.sources, c.source->span))}};
}

json sarif_claim_rules() {
  return json::array(
      {{{"id", "claim-fails"}, {"shortDescription", {{"text", "A claim does not come out as written"}}}},
       {{"id", "claim-unknown"}, {"shortDescription", {{"text", "A claim's search ran out of budget"}}}}});
}

}  // namespace iinv::report
