#include "report/machine_report.hpp"

#include <string>

#include "report/json_report.hpp"
#include "report/sarif_report.hpp"

#ifndef IINV_VERSION
#define IINV_VERSION "0.0.0"
#endif

namespace iinv::report {

using nlohmann::json;

namespace {

std::string indent(int depth) { return std::string(2 * static_cast<std::size_t>(depth), ' '); }

// `value` as dump(2) prints it when it sits `depth` levels deep: every line after the first indented.
std::string nested(const json& value, int depth) {
  const std::string flat = value.dump(2);
  std::string out;
  out.reserve(flat.size());
  for (const char ch : flat) {
    out += ch;
    if (ch == '\n') out += indent(depth);  // a string's own newlines are escaped, so these are the layout's
  }
  return out;
}

}  // namespace

std::optional<MachineFormat> machine_format(std::string_view name) {
  if (name == "json") return MachineFormat::json;
  if (name == "sarif") return MachineFormat::sarif;
  return std::nullopt;
}

MachineReportWriter::MachineReportWriter(std::ostream& out, MachineFormat format) : out_(out), format_(format) {
  out_ << "{\n";
  if (format_ == MachineFormat::json) {
    member("format", "iinv-report", 1);
    out_ << ",\n";
    member("version", report_version, 1);
    out_ << ",\n";
    member("tool", std::string("iinv ") + IINV_VERSION, 1);
    out_ << ",\n";
    open_array("files", 1);
  } else {
    member("$schema", "https://json.schemastore.org/sarif-2.1.0.json", 1);
    out_ << ",\n";
    member("version", "2.1.0", 1);
    out_ << ",\n" << indent(1) << "\"runs\": [\n" << indent(2) << "{\n";
    open_array("results", 3);
  }
}

void MachineReportWriter::element(const json& value, int depth) {
  out_ << (elements_++ == 0 ? "\n" : ",\n") << indent(depth + 1) << nested(value, depth + 1);
}

void MachineReportWriter::open_array(std::string_view key, int depth) {
  out_ << indent(depth) << json(key).dump() << ": [";
  elements_ = 0;
}

void MachineReportWriter::close_array(int depth) {
  if (elements_ > 0) out_ << "\n" << indent(depth);
  out_ << "]";
}

void MachineReportWriter::member(std::string_view key, const json& value, int depth) {
  out_ << indent(depth) << json(key).dump() << ": " << nested(value, depth);
}

void MachineReportWriter::begin_file(const driver::CheckedProgram& p) {
  if (format_ == MachineFormat::json) {
    out_ << (files_++ == 0 ? "\n" : ",\n") << indent(2) << "{\n";
    member("file", p.root.string(), 3);
    out_ << ",\n";
    open_array("claims", 3);
    return;
  }
  const auto& diags = p.diags.items();
  for (const diag::Diagnostic& d : diags) element(sarif_diagnostic_result(*p.sources, d), 3);
  diagnostics_ = diags.size();
}

void MachineReportWriter::claim(const driver::CheckedProgram& p, const driver::CheckedClaim& c) {
  if (format_ == MachineFormat::json) {
    element(claim_json(p, c), 3);
  } else if (const std::optional<json> result = sarif_claim_result(p, c)) {
    element(*result, 3);
  }
}

void MachineReportWriter::end_file(const driver::CheckedProgram& p, const json& members, const json& sarif_results) {
  const auto& diags = p.diags.items();
  if (format_ == MachineFormat::sarif) {
    for (std::size_t i = diagnostics_; i < diags.size(); ++i) element(sarif_diagnostic_result(*p.sources, diags[i]), 3);
    for (const json& r : sarif_results) element(r, 3);
    diagnostics_ = 0;
    return;
  }
  close_array(3);
  out_ << ",\n";
  open_array("diagnostics", 3);
  for (const diag::Diagnostic& d : diags) element(diagnostic_json(*p.sources, d), 3);
  close_array(3);
  for (const auto& [key, value] : members.items()) {
    out_ << ",\n";
    member(key, value, 3);
  }
  out_ << "\n" << indent(2) << "}";
}

void MachineReportWriter::finish(int exit_code, const json& more_rules) {
  if (format_ == MachineFormat::json) {
    elements_ = files_;  // back in `files`
    close_array(1);
    out_ << ",\n";
    member("exit_code", exit_code, 1);
    out_ << "\n}\n";
    return;
  }
  close_array(3);
  json rules = sarif_claim_rules();
  for (const json& r : more_rules) rules.push_back(r);
  const json tool = {{"driver", {{"name", "iinv"}, {"version", IINV_VERSION}, {"rules", std::move(rules)}}}};
  out_ << ",\n";
  member("tool", tool, 3);
  out_ << "\n" << indent(2) << "}\n" << indent(1) << "]\n}\n";
}

}  // namespace iinv::report
