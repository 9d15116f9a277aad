#include "report/json_report.hpp"

#include <sstream>

#include "codec/certificate_json.hpp"
#include "report/machine_report.hpp"

namespace iinv::report {

using nlohmann::json;

namespace {

const char* severity(diag::Severity s) {
  switch (s) {
    case diag::Severity::error: return "error";
    case diag::Severity::warning: return "warning";
    case diag::Severity::note: return "note";
  }
  return "error";
}

}  // namespace

std::string claim_outcome(const prover::ClaimResult& r) {
  if (!r.kernel.accepted()) return "kernel-rejected";
  if (r.verdict == prover::Verdict::unknown) return "unknown";
  return r.as_written ? "as-written" : "not-as-written";
}

json position(const diag::SourceManager& sources, diag::Span span) {
  if (!sources.contains(span.file)) return {{"file", ""}, {"line", 0}, {"column", 0}};
  const diag::SourceFile& f = sources.file(span.file);
  const diag::LineColumn b = f.line_column(span.begin);
  const diag::LineColumn e = f.line_column(std::max(span.end, span.begin));
  return {{"file", f.name()}, {"line", b.line}, {"column", b.column}, {"end_line", e.line}, {"end_column", e.column}};
}

json diagnostic_json(const diag::SourceManager& sources, const diag::Diagnostic& d) {
  json j = {{"severity", severity(d.severity)},
            {"code", d.code},
            {"message", d.message},
            {"location", position(sources, d.span)}};
  if (d.help) j["help"] = *d.help;
  return j;
}

json direction_json(const calc::ResourceTable& r, const prover::DirectionResult& d) {
  json least = json::array();
  for (const calc::ResourceCounts& c : d.least.least_additions) least.push_back(codec::counts_to_json(r, c));
  json j = {{"from", d.from->name},
            {"to", d.to->name},
            {"additions", codec::counts_to_json(r, d.extra)},
            {"served", d.feasibility.status == prover::Feasibility::Status::feasible},
            {"least_additions", std::move(least)},
            {"least_additions_capped", d.least.alternatives_capped},
            {"least_status", !d.least.searched  ? "not searched"
                             : d.least.complete ? "least"
                                                : "best found"},
            {"least_cost", d.least.value},
            {"least_cost_lower_bound", d.least.lower_bound},
            {"least_added_bits", d.channels.unmatched_bits},
            {"channels_ok", d.channels_ok},
            {"unknown", d.unknown}};
  if (d.minimal_ok) j["minimal"] = *d.minimal_ok;
  if (d.feasibility.status == prover::Feasibility::Status::feasible) j["installation"] = d.feasibility.witness;
  return j;
}

json claim_json(const driver::CheckedProgram& p, const driver::CheckedClaim& c) {
  json dirs = json::array();
  for (const prover::DirectionResult& d : c.result.directions) dirs.push_back(direction_json(p.model.resources, d));
  return {{"claim", c.source->text},
          {"location", position(*p.sources, c.source->span)},
          {"verdict", c.result.verdict == prover::Verdict::holds     ? "holds"
                      : c.result.verdict == prover::Verdict::refuted ? "refuted"
                                                                     : "unknown"},
          {"outcome", claim_outcome(c.result)},
          {"kernel", c.result.kernel.accepted() ? "accepted" : kernel::rejection_name(c.result.kernel.rejection)},
          {"search_nodes", c.result.nodes},
          {"directions", std::move(dirs)}};
}

std::string render_machine_report(const std::string& format, const std::vector<driver::CheckedProgram>& programs) {
  const std::optional<MachineFormat> f = machine_format(format);
  if (!f) return {};
  std::ostringstream out;
  MachineReportWriter writer(out, *f);
  for (const driver::CheckedProgram& p : programs) {
    writer.begin_file(p);
    for (const driver::CheckedClaim& c : p.claims) writer.claim(p, c);
    writer.end_file(p);
  }
  writer.finish(driver::exit_code(programs));
  return out.str();
}

}  // namespace iinv::report
