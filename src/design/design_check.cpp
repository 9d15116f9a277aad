#include "design/design_check.hpp"

#include <fmt/format.h>

#include "design/design_output.hpp"
#include "report/json_report.hpp"
#include "report/sarif_report.hpp"

namespace iinv::design {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The declaration's own file, when it is not the program's root but is checked as a root of its own.
bool checked_elsewhere(const driver::CheckedProgram& p, const elab::Design& d, const std::set<fs::path>& roots) {
  if (!p.sources->contains(d.span.file)) return false;
  std::error_code ec;
  const fs::path own = fs::weakly_canonical(fs::absolute(p.sources->file(d.span.file).name(), ec), ec);
  return own != fs::weakly_canonical(p.root, ec) && roots.count(own) > 0;
}

bool fails(const DesignResult& r) {
  return !r.budget_exhausted &&
         (!r.certificates_ok || (r.as_written && !*r.as_written) || (!r.as_written && r.front.empty()));
}

// How bad an exit code is: input errors, then failures, then unknowns, then success.
int severity(int code) { return code == 2 ? 3 : code == 1 ? 2 : code == 3 ? 1 : 0; }

}  // namespace

CheckedDesigns decide_designs(const std::vector<driver::CheckedProgram>& programs,
                              const std::set<fs::path>& checked_roots, const prover::ProverOptions& options) {
  CheckedDesigns out(programs.size());
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const driver::CheckedProgram& p = programs[i];
    if (p.input_errors()) continue;
    for (const elab::Design& d : p.model.designs) {
      if (checked_elsewhere(p, d, checked_roots)) continue;
      CheckedDesign c{&d, run_design(p.model, query_of(d), options)};
      judge(c.result, d);
      out[i].push_back(std::move(c));
    }
  }
  return out;
}

const char* design_outcome(const DesignResult& r) {
  if (r.input_error) return "input-error";
  if (r.budget_exhausted) return "unknown";
  return fails(r) ? "not-as-written" : "as-written";
}

int exit_code_with_designs(int claims_code, const CheckedDesigns& designs) {
  int code = claims_code;
  for (const auto& program : designs) {
    for (const CheckedDesign& c : program) {
      const int d = exit_code(c.result);
      if (severity(d) > severity(code)) code = d;
    }
  }
  return code;
}

void add_designs_to_report(json& report, const std::vector<driver::CheckedProgram>& programs,
                           const CheckedDesigns& designs) {
  int claims_code = report.value("exit_code", 0);
  for (std::size_t i = 0; i < programs.size() && i < report["files"].size(); ++i) {
    if (designs[i].empty()) continue;
    json list = json::array();
    for (const CheckedDesign& c : designs[i]) {
      json j = design_json(programs[i].model, c.result);
      j["location"] = report::position(*programs[i].sources, c.source->span);
      j["outcome"] = design_outcome(c.result);
      list.push_back(std::move(j));
    }
    report["files"][i]["designs"] = std::move(list);
  }
  report["exit_code"] = exit_code_with_designs(claims_code, designs);
}

json design_sarif_results(const diag::SourceManager& sources, const std::vector<const DesignResult*>& results,
                          const std::vector<const elab::Design*>& declarations) {
  json out = json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const DesignResult& r = *results[i];
    const bool unknown = r.budget_exhausted;
    if (!unknown && !fails(r)) continue;
    json result = {{"ruleId", unknown ? "design-unknown" : "design-fails"},
                   {"level", unknown ? "warning" : "error"},
                   {"message", {{"text", "design " + r.query.text + ": " + r.verdict_detail}}}};
    if (i < declarations.size() && declarations[i]) {
      const json pos = report::position(sources, declarations[i]->span);
      std::string uri = pos["file"].get<std::string>();
      if (uri.rfind("./", 0) == 0) uri = uri.substr(2);  // code-scanning services resolve against the root
      result["locations"] =
          json::array({{{"physicalLocation",
                         {{"artifactLocation", {{"uri", uri}}},
                          {"region", {{"startLine", pos["line"]}, {"startColumn", pos["column"]}}}}}}});
    }
    out.push_back(std::move(result));
  }
  return out;
}

void add_designs_to_sarif(json& sarif, const std::vector<driver::CheckedProgram>& programs,
                          const CheckedDesigns& designs) {
  json& run = sarif["runs"][0];
  bool any = false;
  for (std::size_t i = 0; i < programs.size(); ++i) {
    std::vector<const DesignResult*> results;
    std::vector<const elab::Design*> sources;
    for (const CheckedDesign& c : designs[i]) {
      results.push_back(&c.result);
      sources.push_back(c.source);
    }
    any = any || !results.empty();
    for (json& r : design_sarif_results(*programs[i].sources, results, sources)) run["results"].push_back(std::move(r));
  }
  if (!any) return;
  json& rules = run["tool"]["driver"]["rules"];
  rules.push_back({{"id", "design-fails"}, {"shortDescription", {{"text", "A design does not come out as written"}}}});
  rules.push_back({{"id", "design-unknown"}, {"shortDescription", {{"text", "A design's search ran out of budget"}}}});
}

std::string render_machine_report(const std::string& format, const std::vector<driver::CheckedProgram>& programs,
                                  const CheckedDesigns& designs) {
  if (format == "json") {
    json report = report::check_report_json(programs);
    add_designs_to_report(report, programs, designs);
    return report.dump(2) + "\n";
  }
  if (format == "sarif") {
    json sarif = report::sarif_report(programs);
    add_designs_to_sarif(sarif, programs, designs);
    return sarif.dump(2) + "\n";
  }
  return {};
}

void print_checked_designs(std::ostream& out, const driver::CheckedProgram& p,
                           const std::vector<CheckedDesign>& designs, const report::Style& style, bool verbose,
                           bool only_problems) {
  for (const CheckedDesign& c : designs) {
    if (only_problems && std::string_view(design_outcome(c.result)) == "as-written") continue;
    const diag::SourceFile& f = p.sources->file(c.source->span.file);
    const diag::LineColumn at = f.line_column(c.source->span.begin);
    out << fmt::format("{}:{}:{}: ", f.name(), at.line, at.column);
    print_design(out, p.model, c.result, style, verbose);
  }
}

std::string designs_summary(const CheckedDesigns& designs) {
  std::size_t total = 0, as_written = 0, not_as_written = 0, unknown = 0;
  for (const auto& program : designs) {
    for (const CheckedDesign& c : program) {
      ++total;
      const std::string o = design_outcome(c.result);
      if (o == "as-written") ++as_written;
      else if (o == "unknown") ++unknown;
      else ++not_as_written;
    }
  }
  if (total == 0) return "";
  return fmt::format("; {} design(s): {} as written, {} not as written, {} unknown", total, as_written, not_as_written,
                     unknown);
}

}  // namespace iinv::design
