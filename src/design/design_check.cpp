#include "design/design_check.hpp"

#include <algorithm>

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

std::vector<CheckedDesign> decide_designs_of(const driver::CheckedProgram& p, const std::set<fs::path>& checked_roots,
                                             const prover::ProverOptions& options) {
  std::vector<CheckedDesign> out;
  if (p.input_errors()) return out;
  for (const elab::Design& d : p.model.designs) {
    if (checked_elsewhere(p, d, checked_roots)) continue;
    CheckedDesign c{&d, run_design(p.model, query_of(d), options)};
    judge(c.result, d);
    out.push_back(std::move(c));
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

json report_members(const driver::CheckedProgram& p, const std::vector<CheckedDesign>& designs) {
  if (designs.empty()) return json::object();
  json list = json::array();
  for (const CheckedDesign& c : designs) {
    json j = design_json(p.model, c.result);
    j["location"] = report::position(*p.sources, c.source->span);
    j["outcome"] = design_outcome(c.result);
    list.push_back(std::move(j));
  }
  return {{"designs", std::move(list)}};
}

json sarif_results(const driver::CheckedProgram& p, const std::vector<CheckedDesign>& designs) {
  std::vector<const DesignResult*> results;
  std::vector<const elab::Design*> sources;
  for (const CheckedDesign& c : designs) {
    results.push_back(&c.result);
    sources.push_back(c.source);
  }
  return design_sarif_results(*p.sources, results, sources);
}

json sarif_rules(const CheckedDesigns& designs) {
  const bool any = std::any_of(designs.begin(), designs.end(), [](const auto& d) { return !d.empty(); });
  if (!any) return json::array();
  return json::array(
      {{{"id", "design-fails"}, {"shortDescription", {{"text", "A design does not come out as written"}}}},
       {{"id", "design-unknown"}, {"shortDescription", {{"text", "A design's search ran out of budget"}}}}});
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
      result["locations"] = report::sarif_locations(report::position(sources, declarations[i]->span));
    }
    out.push_back(std::move(result));
  }
  return out;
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
