// Lints (docs/language.md §10): each expected warning is read off the small spec above it by hand: which
// names nothing uses, which resources no program needs, which claims compare a side with itself.
#include <gtest/gtest.h>

#include "driver/check.hpp"

namespace iinv::lint {
namespace {

// "CODE line:column" of every diagnostic, in order.
std::vector<std::string> found(const std::string& text, LintOptions options = {}) {
  const driver::CheckedProgram p = driver::load_text("lint.iinv", text, options);
  std::vector<std::string> out;
  for (const diag::Diagnostic& d : p.diags.items()) {
    const diag::LineColumn at = p.sources->file(d.span.file).line_column(d.span.begin);
    out.push_back(d.code + " " + std::to_string(at.line) + ":" + std::to_string(at.column));
  }
  return out;
}

const std::string base = "resource motor : effector;\nskill push uses motor;\nskill pull uses motor;\n";

TEST(Lint, ANameNothingUsesInASpecWithClaims) {
  // sonar (line 4) is declared and named nowhere else; motor, push and pull are used.
  EXPECT_EQ(found(base + "resource sonar : sensor;\nclaim push <=0 pull;\n"), std::vector<std::string>{"W0611 4:10"});
}

TEST(Lint, ANameUsedOnlyByAReBindingIsUsed) {
  // Robot r2 (line 6) appears only in the re-binding of line 8, so it is used; robot r (line 5) in p's agent.
  // Unused: the base's skill pull (line 3; only push runs) and sonar (line 4), each named once, where declared.
  EXPECT_EQ(found(base + "resource sonar : sensor;\nrobot r has motor;\nrobot r2 has motor;\n"
                         "protocol p { agent a : r runs push; }\nprotocol q = p with a : r2;\nclaim q <=0 p;\n"),
            (std::vector<std::string>{"W0611 3:7", "W0611 4:10"}));
}

TEST(Lint, ALibraryWithoutClaimsIsNotLinted) { EXPECT_TRUE(found(base + "resource sonar : sensor;\n").empty()); }

TEST(Lint, AnAllowCommentOnTheLineOrTheLineAboveSilencesItsCodeOnly) {
  EXPECT_TRUE(found(base + "resource sonar : sensor;  # iinv: allow(W0611)\nclaim push <=0 pull;\n").empty());
  EXPECT_TRUE(found(base + "# iinv: allow(W0612, W0611)\nresource sonar : sensor;\nclaim push <=0 pull;\n").empty());
  EXPECT_EQ(found(base + "resource sonar : sensor;  # iinv: allow(W0613)\nclaim push <=0 pull;\n"),
            std::vector<std::string>{"W0611 4:10"});
}

TEST(Lint, ErrorsAreNeverSilenced) {
  // E0501 (an unknown resource on robot r) stays, whatever the comment says.
  EXPECT_EQ(found(base + "robot r has sonr;  # iinv: allow(E0501)\nclaim push <=0 pull;\n"),
            std::vector<std::string>{"E0501 4:13"});
}

TEST(Lint, AClaimComparingASideWithItself) {
  // Line 4 holds by reflexivity, line 5 can only fail; line 6 compares two skills.
  EXPECT_EQ(found(base + "claim push <=0 push;\nclaim not push <=0 push;\nclaim push <=0 pull;\n"),
            (std::vector<std::string>{"W0613 4:1", "W0613 5:1"}));
}

TEST(Lint, IdleResourcesOnlyWhenPedantic) {
  // Agent a (line 6, column 20) runs push, which needs motor only: r's sonar is idle. Agent b's robot has
  // just the motor.
  const std::string text = base +
                           "resource sonar : sensor;\nrobot r has motor, sonar;\nprotocol p { agent a : r runs push; "
                           "agent b : m runs pull; }\nrobot m has motor;\nclaim push <=0 p;\n";
  EXPECT_TRUE(found(text).empty());
  EXPECT_EQ(found(text, LintOptions{true}), std::vector<std::string>{"W0612 6:20"});
}

TEST(Lint, MechanicsThatRealizeASkillAreUsed) {
  // Agent a (line 6, column 20) runs push on r, whose ramp realizes push: D(push) on r is {ramp}, so the
  // ramp is what a runs on and the motor is idle (docs/language.md §5, the realizes law). Agent b's robot
  // has just the motor. Before, the ramp was reported idle too, as no cover counts a mechanics resource.
  const std::string text = base +
                           "resource ramp : mechanics realizes push;\nrobot r has motor, ramp;\n"
                           "protocol p { agent a : r runs push; agent b : m runs pull; }\nrobot m has motor;\n"
                           "claim push <=0 p;\n";
  EXPECT_EQ(found(text, LintOptions{true}), std::vector<std::string>{"W0612 6:20"});
  const driver::CheckedProgram p = driver::load_text("lint.iinv", text, LintOptions{true});
  ASSERT_EQ(p.diags.items().size(), 1u);
  EXPECT_NE(p.diags.items()[0].message.find("whose motor is never used"), std::string::npos)
      << p.diags.items()[0].message;
}

}  // namespace
}  // namespace iinv::lint
