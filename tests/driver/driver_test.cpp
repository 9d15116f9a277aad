// Unit tests of the driver (src/driver): the exit code of docs/language.md §8 from claim outcomes, the
// expansion of inputs, and one program from text to kernel-checked verdicts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "driver/check.hpp"

namespace iinv::driver {
namespace {

namespace fs = std::filesystem;

// A program whose claims came out as given; the kernel accepted each unless `rejected`.
CheckedProgram with_outcomes(std::initializer_list<std::pair<prover::Verdict, bool>> outcomes, bool rejected = false) {
  CheckedProgram p;
  for (const auto& [verdict, as_written] : outcomes) {
    CheckedClaim c;
    c.result.verdict = verdict;
    c.result.as_written = as_written;
    if (rejected) c.result.kernel.rejection = kernel::Rejection::bound_false;
    p.claims.push_back(std::move(c));
  }
  return p;
}

std::vector<CheckedProgram> programs_of(CheckedProgram a, CheckedProgram b) {
  std::vector<CheckedProgram> out;
  out.push_back(std::move(a));
  out.push_back(std::move(b));
  return out;
}

using prover::Verdict;

TEST(ExitCode, FollowsTheTableOfTheManual) {
  // §8: 0 all as written; 1 some claim not as written (or a rejected certificate); 2 input errors;
  // 3 some verdict unknown and none is 1. Each case below is one row, or the order between two rows.
  EXPECT_EQ(exit_code(programs_of(with_outcomes({{Verdict::holds, true}}), with_outcomes({{Verdict::refuted, true}}))),
            0);
  EXPECT_EQ(exit_code(programs_of(with_outcomes({{Verdict::holds, true}}), with_outcomes({{Verdict::holds, false}}))),
            1);
  EXPECT_EQ(exit_code(programs_of(with_outcomes({{Verdict::unknown, false}}), with_outcomes({}))), 3);
  EXPECT_EQ(
      exit_code(programs_of(with_outcomes({{Verdict::unknown, false}}), with_outcomes({{Verdict::refuted, false}}))),
      1);  // a failure outranks an unknown
  // The kernel's rejection is a failure whatever the verdict said.
  EXPECT_EQ(exit_code(programs_of(with_outcomes({{Verdict::holds, true}}, true), with_outcomes({}))), 1);
  CheckedProgram broken = with_outcomes({});
  broken.diags.error(diag::Span{}, "E0001", "syntax");
  EXPECT_EQ(exit_code(programs_of(std::move(broken), with_outcomes({{Verdict::holds, false}}))), 2);  // errors first
  EXPECT_EQ(exit_code({}), 0);
}

TEST(ExpandInputs, DirectoriesGiveTheirSpecFilesSortedAndFilesStayAsGiven) {
  const fs::path dir = fs::temp_directory_path() / ("iinv-expand-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  for (const char* name : {"b.iinv", "a.iinv", "notes.txt", "sub/c.iinv"}) std::ofstream(dir / name) << "\n";
  const std::vector<fs::path> found = expand_inputs({dir.string(), "given.iinv"});
  fs::remove_all(dir);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0], dir / "a.iinv");
  EXPECT_EQ(found[1], dir / "b.iinv");
  EXPECT_EQ(found[2], dir / "sub" / "c.iinv");  // searched recursively; notes.txt is not a spec
  EXPECT_EQ(found[3], fs::path("given.iinv"));  // not looked at: loading reports a missing file
}

// The eye costs 1: `seeing <= blind` fails without it and holds with it (worked by hand: blind's robot has
// the motor that both skills need, but no eye).
const char* const eye_spec =
    "resource motor : effector;\n"
    "resource eye : sensor;\n"
    "skill seeing uses motor, eye;\n"
    "skill blind uses motor;\n"
    "claim not seeing <=0 blind;\n"
    "claim seeing <=0 blind + eye;\n"
    "claim seeing <=0 blind;\n";

TEST(DecideAll, ChecksEveryClaimWithTheKernelAndBindsItsSources) {
  CheckedProgram p = load_text("t.iinv", eye_spec);
  ASSERT_FALSE(p.input_errors());
  decide_all(p, prover::ProverOptions{});
  ASSERT_EQ(p.claims.size(), 3u);
  EXPECT_TRUE(p.claims[0].result.as_written);
  EXPECT_EQ(p.claims[0].result.verdict, Verdict::refuted);
  EXPECT_TRUE(p.claims[1].result.as_written);
  EXPECT_EQ(p.claims[1].result.verdict, Verdict::holds);
  EXPECT_FALSE(p.claims[2].result.as_written);
  for (const CheckedClaim& c : p.claims) {
    EXPECT_TRUE(c.result.kernel.accepted()) << c.source->text;
    ASSERT_TRUE(c.result.certificate != nullptr);
    ASSERT_EQ(c.result.certificate->sources.size(), 1u);
    EXPECT_EQ(c.result.certificate->sources[0].path, "t.iinv");
  }
  std::vector<CheckedProgram> one;
  one.push_back(std::move(p));
  EXPECT_EQ(exit_code(one), 1);  // the third claim is not as written
}

TEST(DecideAll, ReleasingAClaimsEvidenceKeepsWhatTheExitCodeReads) {
  // The same three claims as above, each released as soon as it is decided (as `iinv check` does for its text
  // report): the verdicts, the kernel's word and the exit code (1, the third is not as written) are those of
  // the kept run; the sides, the directions and the certificate are gone.
  CheckedProgram p = load_text("t.iinv", eye_spec);
  ASSERT_FALSE(p.input_errors());
  decide_all(p, prover::ProverOptions{}, [](const CheckedProgram&, CheckedClaim& c) {
    EXPECT_FALSE(c.result.directions.empty());  // still there when the callback renders the claim
    release_evidence(c);
  });
  ASSERT_EQ(p.claims.size(), 3u);
  const Verdict verdicts[] = {Verdict::refuted, Verdict::holds, Verdict::refuted};
  const bool as_written[] = {true, true, false};
  for (std::size_t i = 0; i < 3; ++i) {
    const prover::ClaimResult& r = p.claims[i].result;
    EXPECT_EQ(r.verdict, verdicts[i]);
    EXPECT_EQ(r.as_written, as_written[i]);
    EXPECT_TRUE(r.kernel.accepted());
    EXPECT_TRUE(r.directions.empty());
    EXPECT_EQ(r.certificate, nullptr);
    EXPECT_EQ(r.lhs, nullptr);
    EXPECT_EQ(r.rhs, nullptr);
  }
  std::vector<CheckedProgram> one;
  one.push_back(std::move(p));
  EXPECT_EQ(exit_code(one), 1);
}

TEST(DecideAll, DecidesNothingInAProgramWithInputErrors) {
  CheckedProgram p = load_text("t.iinv", "skill s uses nothing;\nclaim s <=0 s;\n");
  ASSERT_TRUE(p.input_errors());
  decide_all(p, prover::ProverOptions{});
  EXPECT_TRUE(p.claims.empty());
}

}  // namespace
}  // namespace iinv::driver
