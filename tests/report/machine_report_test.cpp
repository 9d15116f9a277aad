// Unit tests of the machine renderings (src/report): claim outcomes, positions, the JSON report's summary
// and SARIF's results, on a program whose diagnostics and verdicts are worked by hand below.
#include <gtest/gtest.h>

#include "driver/check.hpp"
#include "report/json_report.hpp"
#include "report/sarif_report.hpp"

namespace iinv::report {
namespace {

using nlohmann::json;

// Line 2 draws W0303 (`bits` on a sensor, docs/language.md §3.1) at its start. Of the claims, the first
// comes out as written (the eye is missing), the second does not (without the eye it cannot hold).
const char* const spec =
    "resource motor : effector;\n"
    "resource eye : sensor bits 8;\n"
    "skill seeing uses motor, eye;\n"
    "skill blind uses motor;\n"
    "claim not seeing <=0 blind;\n"
    "claim seeing <=0 blind;\n";

std::vector<driver::CheckedProgram> decided(const std::string& name) {
  std::vector<driver::CheckedProgram> out;
  out.push_back(driver::load_text(name, spec));
  driver::decide_all(out.back(), prover::ProverOptions{});
  return out;
}

TEST(ClaimOutcome, NamesEachOfTheFourOutcomes) {
  prover::ClaimResult r;
  r.verdict = prover::Verdict::holds;
  r.as_written = true;
  EXPECT_EQ(claim_outcome(r), "as-written");
  r.as_written = false;
  EXPECT_EQ(claim_outcome(r), "not-as-written");
  r.verdict = prover::Verdict::unknown;
  EXPECT_EQ(claim_outcome(r), "unknown");
  r.kernel.rejection = kernel::Rejection::tree_incomplete;
  EXPECT_EQ(claim_outcome(r), "kernel-rejected");  // whatever the verdict
}

TEST(Position, GivesTheSpanStartAndEndOneBased) {
  diag::SourceManager sources;
  const diag::FileId id = sources.add("f.iinv", "ab\ncde\n");
  // Bytes 4-6 are "de" on line 2: columns 2 to 4 (the end is just past the span).
  EXPECT_EQ(position(sources, diag::Span{id, 4, 6}),
            (json{{"file", "f.iinv"}, {"line", 2}, {"column", 2}, {"end_line", 2}, {"end_column", 4}}));
}

TEST(JsonReport, CountsTheDiagnosticsAndClaimsAndCarriesTheExitCode) {
  const json j = check_report_json(decided("t.iinv"));
  ASSERT_EQ(j["files"].size(), 1u);
  const json& file = j["files"][0];
  ASSERT_EQ(file["diagnostics"].size(), 1u);
  EXPECT_EQ(file["diagnostics"][0]["code"], "W0303");
  EXPECT_EQ(file["diagnostics"][0]["location"]["line"], 2);
  ASSERT_EQ(file["claims"].size(), 2u);
  EXPECT_EQ(file["claims"][0]["outcome"], "as-written");
  EXPECT_EQ(file["claims"][1]["outcome"], "not-as-written");
  EXPECT_EQ(j["exit_code"], 1);
}

TEST(Sarif, OneResultPerDiagnosticAndPerClaimNotAsWrittenWithRepositoryRelativeUris) {
  const json s = sarif_report(decided("./specs/t.iinv"));
  EXPECT_EQ(s["version"], "2.1.0");
  const json& results = s["runs"][0]["results"];
  ASSERT_EQ(results.size(), 2u);  // the warning, and the second claim; the first claim is as written
  EXPECT_EQ(results[0]["ruleId"], "W0303");
  EXPECT_EQ(results[0]["level"], "warning");
  EXPECT_EQ(results[1]["ruleId"], "claim-fails");
  EXPECT_EQ(results[1]["level"], "error");
  const json& where = results[1]["locations"][0]["physicalLocation"];
  EXPECT_EQ(where["artifactLocation"]["uri"], "specs/t.iinv");  // the leading "./" dropped
  EXPECT_EQ(where["region"]["startLine"], 6);
  EXPECT_EQ(where["region"]["startColumn"], 1);
}

}  // namespace
}  // namespace iinv::report
