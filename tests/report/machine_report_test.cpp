// Unit tests of the machine renderings (src/report): claim outcomes, positions, the JSON report's summary
// and SARIF's results, on a program whose diagnostics and verdicts are worked by hand below.
#include <gtest/gtest.h>

#include <sstream>

#include "driver/check.hpp"
#include "report/json_report.hpp"
#include "report/machine_report.hpp"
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

// The whole report as `iinv check --format json|sarif` writes it, read back.
json check_report_json(const std::vector<driver::CheckedProgram>& programs) {
  return json::parse(render_machine_report("json", programs));
}
json sarif_report(const std::vector<driver::CheckedProgram>& programs) {
  return json::parse(render_machine_report("sarif", programs));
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

// The writer lays its pieces out as nlohmann::json's dump(2) would lay out the whole: read back with the
// member order kept, the report dumps to the very same text.
TEST(MachineReportWriter, WritesWhatDumpWritesInTheWritersMemberOrder) {
  for (const char* format : {"json", "sarif"}) {
    const std::string text = render_machine_report(format, decided("t.iinv"));
    EXPECT_EQ(nlohmann::ordered_json::parse(text).dump(2) + "\n", text) << format;
  }
}

// `iinv check` writes each claim as soon as it is decided and then releases its evidence. The claim is in
// the stream before the next one is decided, and its directions (evidence) are there after the release.
// The second claim's least addition is worked by hand: `blind` has the motor and lacks only the eye, one
// sensor at the default cost 1 (docs/language.md §3).
TEST(MachineReportWriter, WritesEachClaimBeforeTheNextIsDecidedSoItsEvidenceCanBeReleased) {
  driver::CheckedProgram p = driver::load_text("t.iinv", spec);
  std::ostringstream out;
  MachineReportWriter writer(out, MachineFormat::json);
  writer.begin_file(p);
  std::vector<std::string> seen_when_decided;
  driver::decide_all(p, prover::ProverOptions{}, [&](const driver::CheckedProgram& program, driver::CheckedClaim& c) {
    seen_when_decided.push_back(out.str());
    writer.claim(program, c);
    driver::release_evidence(c);
    EXPECT_TRUE(c.result.directions.empty());
  });
  writer.end_file(p, {{"designs", json::array()}});
  writer.finish(0);
  ASSERT_EQ(seen_when_decided.size(), 2u);
  EXPECT_EQ(seen_when_decided[0].find("not seeing <=0 blind"), std::string::npos);
  EXPECT_NE(seen_when_decided[1].find("not seeing <=0 blind"), std::string::npos);  // written, and not yet the 2nd
  EXPECT_EQ(seen_when_decided[1].find("\"seeing <=0 blind\""), std::string::npos);
  const json j = json::parse(out.str());
  const json& claims = j["files"][0]["claims"];
  ASSERT_EQ(claims.size(), 2u);
  const json& d = claims[1]["directions"][0];
  EXPECT_EQ(d["least_additions"], json::array({{{"eye", 1}}}));
  EXPECT_EQ(d["least_cost"], 1);
  EXPECT_EQ(d["least_status"], "least");
  EXPECT_EQ(j["files"][0]["designs"], json::array());  // the front end's own members follow the diagnostics
  EXPECT_EQ(j["files"][0]["diagnostics"].size(), 1u);
}

// SARIF keeps each program's diagnostics: those of loading before its claims, and those added while its
// claims were decided (the `--pedantic` lints) after them.
TEST(MachineReportWriter, SarifWritesDiagnosticsAddedWhileDecidingAfterTheClaims) {
  std::vector<driver::CheckedProgram> programs = decided("t.iinv");
  driver::CheckedProgram& p = programs.front();
  std::ostringstream out;
  MachineReportWriter writer(out, MachineFormat::sarif);
  writer.begin_file(p);
  for (const driver::CheckedClaim& c : p.claims) writer.claim(p, c);
  p.diags.warning(p.claims.front().source->span, "W0614", "a later lint");
  writer.end_file(p, json::object(), json::array({{{"ruleId", "design-fails"}}}));
  writer.finish(0, json::array({{{"id", "design-fails"}}}));
  const json s = json::parse(out.str());
  const json& results = s["runs"][0]["results"];
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0]["ruleId"], "W0303");
  EXPECT_EQ(results[1]["ruleId"], "claim-fails");
  EXPECT_EQ(results[2]["ruleId"], "W0614");
  EXPECT_EQ(results[3]["ruleId"], "design-fails");
  const json& rules = s["runs"][0]["tool"]["driver"]["rules"];
  ASSERT_EQ(rules.size(), 3u);  // the two claim rules, then the one given
  EXPECT_EQ(rules[2]["id"], "design-fails");
}

}  // namespace
}  // namespace iinv::report
