// SARIF 2.1.0 for code-scanning services: each diagnostic, and each claim that does not come out as written
// (or is unknown), as a result located at its span, so CI annotates the spec line.
#include "report/sarif_report.hpp"

#include "report/json_report.hpp"
#include "report/proof_text.hpp"

#ifndef IINV_VERSION
#define IINV_VERSION "0.0.0"
#endif

namespace iinv::report {

using nlohmann::json;

json sarif_report(const std::vector<driver::CheckedProgram>& programs) {
  json results = json::array();
  auto region = [](const json& pos) {
    return json{{"startLine", pos["line"]},
                {"startColumn", pos["column"]},
                {"endLine", pos["end_line"]},
                {"endColumn", pos["end_column"]}};
  };
  // Code-scanning services resolve URIs against the repository root: drop a leading "./".
  auto uri = [](std::string file) { return file.rfind("./", 0) == 0 ? file.substr(2) : file; };
  auto location = [&](const json& pos) {
    return json::array(
        {{{"physicalLocation",
           {{"artifactLocation", {{"uri", uri(pos["file"].get<std::string>())}}}, {"region", region(pos)}}}}});
  };
  for (const driver::CheckedProgram& p : programs) {
    for (const diag::Diagnostic& d : p.diags.items()) {
      const json pos = position(*p.sources, d.span);
      results.push_back({{"ruleId", d.code.empty() ? "iinv" : d.code},
                         {"level", d.severity == diag::Severity::error ? "error" : "warning"},
                         {"message", {{"text", d.message + (d.help ? " (" + *d.help + ")" : "")}}},
                         {"locations", location(pos)}});
    }
    for (const driver::CheckedClaim& c : p.claims) {
      const std::string o = claim_outcome(c.result);
      if (o == "as-written") continue;
      std::string text = "claim " + c.source->text + ": ";
      text += o == "unknown"           ? "unknown (search budget ran out)"
              : o == "kernel-rejected" ? "the kernel rejected the certificate"
                                       : std::string("does not come out as written: the relation ") +
                                             (c.result.verdict == prover::Verdict::holds ? "holds" : "is refuted");
      for (const prover::DirectionResult& d : c.result.directions) {
        text += "; " + d.from->name + " <= " + d.to->name + " needs R* = " + format_least(p.model.resources, d.least) +
                ", k* = " + std::to_string(d.channels.unmatched_bits);
      }
      results.push_back({{"ruleId", o == "unknown" ? "claim-unknown" : "claim-fails"},
                         {"level", o == "unknown" ? "warning" : "error"},
                         {"message", {{"text", text}}},
                         {"locations", location(position(*p.sources, c.source->span))}});
    }
  }
  json rules =
      json::array({{{"id", "claim-fails"}, {"shortDescription", {{"text", "A claim does not come out as written"}}}},
                   {{"id", "claim-unknown"}, {"shortDescription", {{"text", "A claim's search ran out of budget"}}}}});
  return {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs", json::array({{{"tool", {{"driver", {{"name", "iinv"}, {"version", IINV_VERSION}, {"rules", rules}}}}},
                             {"results", std::move(results)}}})}};
}

}  // namespace iinv::report
