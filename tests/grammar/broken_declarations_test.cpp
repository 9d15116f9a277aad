// Declarations dropped by error recovery after their name was read stay declared ("declared, but
// broken"): the parser records them, and elab reports no follow-on error at their uses, while every
// independent error is still reported. Line and column numbers are counted by hand from the texts.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "conformance_suite.hpp"
#include "elab/elaborate.hpp"
#include "elab/loader.hpp"
#include "test_support.hpp"

namespace iinv::grammar::testing {
namespace {

namespace fs = std::filesystem;

// Parses and elaborates `text` as a one-file program (imports resolve against `base`), and renders the
// diagnostics as "line:col: message [code]", one a line, in the order the CLI prints them.
std::string check(const std::string& text, const fs::path& base = fs::current_path()) {
  diag::SourceManager sources;
  diag::Diagnostics diags;
  const elab::LoadedProgram program = elab::load_text("test.iinv", text, base, sources, diags);
  elab::elaborate(program, diags);
  diags.sort_and_unique();
  std::ostringstream out;
  for (const auto& d : diags.items()) {
    const auto lc = sources.file(d.span.file).line_column(d.span.begin);
    out << lc.line << ":" << lc.column << ": " << d.message << " [" << d.code << "]\n";
  }
  return out.str();
}

TEST(BrokenDeclarations, TheParserRecordsNameAndKind) {
  auto p = parse_text(
      "resource a : ;\n"
      "robot R has a b;\n"
      "skill s(x) uses ;\n"
      "protocol P = ;\n"
      "scenario lab x 1;\n"
      "part plate { (0, 0) }\n");
  ASSERT_EQ(p->file.broken.size(), 6u) << p->messages();
  using Kind = ast::BrokenDecl::Kind;
  const std::vector<std::pair<Kind, std::string>> expected = {{Kind::resource, "a"},   {Kind::robot, "R"},
                                                              {Kind::skill, "s"},      {Kind::protocol, "P"},
                                                              {Kind::scenario, "lab"}, {Kind::part, "plate"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(p->file.broken[i].kind, expected[i].first) << i;
    EXPECT_EQ(p->file.broken[i].name.text, expected[i].second) << i;
    EXPECT_EQ(p->text(p->file.broken[i].name.span), expected[i].second) << i;
  }
  EXPECT_TRUE(p->file.declarations.empty());
}

TEST(BrokenDeclarations, NothingIsRecordedWhenTheNameItselfFailed) {
  // The error is at the name (a reserved word, a missing name) or the statement declares nothing.
  for (const char* text : {"resource if : sensor;", "robot has a;", "skill 1x uses a;", "claim a <= ;",
                           "import \"lib.iinv;\nskill", "frobnicate x;"}) {
    auto p = parse_text(text);
    EXPECT_TRUE(p->diags.has_errors()) << text;
    EXPECT_TRUE(p->file.broken.empty()) << text;
    EXPECT_TRUE(p->file.broken_imports.empty()) << text;
  }
}

TEST(BrokenDeclarations, ARealSyntaxErrorIsReportedAsBefore) {
  // The messages are those of Errors.SeveralErrorsInOneFileAreAllReported: recording changes none.
  auto p = parse_text("resource a : ;\nskill repeat uses b;\nskill s = a |;\n");
  EXPECT_EQ(p->messages(),
            "1:14: expected a resource kind in the resource declaration, found `;` [E0001]\n"
            "2:7: `repeat` is a reserved word and cannot be used as a skill name in the skill declaration "
            "[E0002]\n"
            "3:14: expected a program in the skill declaration, found `;` [E0001]\n");
  ASSERT_EQ(p->file.broken.size(), 2u);  // `a` and `s`, not `repeat`
}

TEST(BrokenDeclarations, DroppedAgentItemsKeepTheirNamesInTheProtocol) {
  auto p = parse_text("protocol P {\n  agent a, b[3] : R runs ;\n  agent c : R runs x;\n  agent : R runs x;\n}");
  ASSERT_EQ(p->file.declarations.size(), 1u) << p->messages();
  const auto& proto = p->get<ast::ProtocolDecl>(0);
  ASSERT_EQ(proto.broken_agents.size(), 2u);
  EXPECT_EQ(proto.broken_agents[0].text, "a");
  EXPECT_EQ(proto.broken_agents[1].text, "b");
  EXPECT_EQ(p->text(proto.broken_agents[1].span), "b");
  EXPECT_EQ(proto.items.size(), 1u);  // agent c
}

TEST(BrokenDeclarations, ImportWithAnErrorAfterItsPathKeepsThePath) {
  auto p = parse_text("import \"lib.iinv\" now;\nskill s uses a;");
  EXPECT_EQ(p->messages(), "1:19: expected ';' after the import, found `now` [E0001]\n");
  ASSERT_EQ(p->file.broken_imports.size(), 1u);
  EXPECT_EQ(p->file.broken_imports[0].path, "lib.iinv");
  EXPECT_EQ(p->text(p->file.broken_imports[0].path_span), "\"lib.iinv\"");
}

// The example of the bug report: before, 3:16 and 4:17 were reported as "unknown resource 'a'".
TEST(BrokenDeclarations, UsesOfABrokenNameRaiseNoFollowOnErrors) {
  EXPECT_EQ(check("resource a : ;\n"
                  "resource b : sensor;\n"
                  "robot R has b, a;\n"
                  "skill s uses b, a;\n"
                  "protocol P {\n"
                  "  agent x : R runs s;\n"
                  "}\n"
                  "claim P <=0 P;\n"),
            "1:14: expected a resource kind in the resource declaration, found `;` [E0001]\n");
}

// The test that can fail the other way: suppressing too much would hide these.
TEST(BrokenDeclarations, IndependentErrorsAfterABrokenDeclarationAreStillReported) {
  EXPECT_EQ(check("resource sonar : ;\n"  // 1:18
                  "resource eye : sensor;\n"
                  "skill s uses eye, sonar, camera;\n"  // `camera` at 3:26 is unknown, `sonar` is not
                  "skill t uses sonr;\n"                // 4:14: a suggestion may name the broken `sonar`
                  "robot R has s;\n"                    // 5:13: a skill where a resource belongs
                  "claim s <= qq;\n"),                  // 6:12
            "1:18: expected a resource kind in the resource declaration, found `;` [E0001]\n"
            "3:26: unknown resource 'camera' [E0401]\n"
            "4:14: unknown resource 'sonr'; did you mean 'sonar'? [E0401]\n"
            "5:13: 's' is a skill, not a resource [E0501]\n"
            "6:12: unknown protocol or skill 'qq' [E0602]\n");
}

TEST(BrokenDeclarations, AKindMismatchWithABrokenNameIsReported) {
  // `steer` is known to be a skill even though its body is broken; using it as a robot is a mistake of
  // its own, and its note points at the broken declaration.
  EXPECT_EQ(check("skill steer = |;\nprotocol P { agent x : steer runs skip; }\n"),
            "1:15: expected a program in the skill declaration, found `|` [E0001]\n"
            "2:24: 'steer' is a skill, not a robot [E0511]\n");
}

TEST(BrokenDeclarations, AgentsOnBrokenRobotsOrRunningBrokenSkillsAreNotChecked) {
  EXPECT_EQ(check("resource motor : effector;\n"
                  "resource eye : sensor;\n"
                  "robot Blind has motor;\n"
                  "robot Broken has motor eye;\n"  // 4:24
                  "skill look uses eye;\n"
                  "skill scan = look | ;\n"  // 6:21
                  "skill wait = later;\n"    // on a broken skill through one declared after it
                  "skill later = scan | look;\n"
                  "skill glance = watch | look;\n"  // 9:16: unknown skill, reported
                  "protocol P {\n"
                  "  agent a : Broken runs look;\n"  // broken robot: no demand check
                  "  agent b : Blind runs wait;\n"   // broken skill underneath: no demand check
                  "  agent c : Blind runs look;\n"   // 13:9: a real unmet demand
                  "}\n"),
            "4:24: expected ';' after the robot declaration, found `eye` [E0001]\n"
            "6:21: expected a program in the skill declaration, found `;` [E0001]\n"
            "9:16: unknown skill 'watch' [E0410]\n"
            "13:9: agent 'c' needs 'eye' but robot 'Blind' has nothing that serves it [E0514]\n");
}

TEST(BrokenDeclarations, ProtocolsAgentsAndClaimsOnBrokenOnesRaiseNoFollowOnErrors) {
  EXPECT_EQ(check("resource motor : effector;\n"
                  "robot R has motor;\n"
                  "skill go uses motor;\n"
                  "protocol P {\n"
                  "  agent a : R runs go;\n"
                  "  agent b : R runs ;\n"  // 6:20
                  "  link a -> b : ping bits 1;\n"
                  "  couple a, b through box;\n"
                  "  link a -> d : ping bits 1;\n"  // 9:13: `d` is unknown
                  "}\n"
                  "protocol Q = ;\n"              // 11:14
                  "protocol S = P with b : R;\n"  // `b` is broken in P: no "has no agent"
                  "protocol T = Q with a : R;\n"  // the base is broken
                  "protocol U = T with a : R;\n"  // the base failed only because of Q
                  "claim P <= Q;\n"
                  "claim U <= S;\n"
                  "claim not Q =0 P;\n"
                  "claim P <= Z;\n"),  // 18:12
            "6:20: expected a program in the agent item, found `;` [E0001]\n"
            "9:13: unknown agent 'd' in protocol 'P' [E0521]\n"
            "11:14: expected a protocol name in the protocol declaration, found `;` [E0001]\n"
            "18:12: unknown protocol or skill 'Z' [E0602]\n");
}

TEST(BrokenDeclarations, ReBindingsKeepWhatTheBaseCouldNotCheck) {
  EXPECT_EQ(check("resource motor : effector;\n"
                  "resource eye : sensor;\n"
                  "robot Blind has motor;\n"
                  "robot Both has motor, eye;\n"
                  "skill look uses eye;\n"
                  "skill scan = look | ;\n"  // 6:21
                  "protocol P {\n"
                  "  agent a : Both runs scan;\n"
                  "  agent b : Both runs look;\n"
                  "}\n"
                  "protocol Q = P with a : Blind;\n"    // `a`'s demand is only partly known: not checked
                  "protocol R = P with b : Blind;\n"),  // 12:25: `b` needs the eye Blind lacks
            "6:21: expected a program in the skill declaration, found `;` [E0001]\n"
            "12:25: agent 'b' on robot 'Blind' needs 'eye', which the robot cannot serve [E0514]\n");
}

TEST(BrokenDeclarations, ADuplicateOfABrokenNameIsStillADuplicate) {
  // Fixing the syntax error would not fix this one, so it is reported too.
  EXPECT_EQ(check("resource a : ;\nresource a : sensor;\nskill s uses a;\n"),
            "1:14: expected a resource kind in the resource declaration, found `;` [E0001]\n"
            "2:10: 'a' is declared twice (first as a resource) [E0201]\n");
}

TEST(BrokenDeclarations, ABrokenImportIsStillFollowed) {
  // The conformance suite's lib_a.iinv declares `resource motor : effector;` and nothing else.
  IINV_SKIP_WITHOUT_CONFORMANCE();
  const fs::path lib_dir = conformance_suite::dir() / "errors";
  ASSERT_TRUE(fs::exists(lib_dir / "lib_a.iinv"));
  EXPECT_EQ(check("import \"lib_a.iinv\" now;\nskill go uses motor;\nskill stop uses brake;\n", lib_dir),
            "1:21: expected ';' after the import, found `now` [E0001]\n"
            "3:17: unknown resource 'brake' [E0401]\n");
}

}  // namespace
}  // namespace iinv::grammar::testing

namespace iinv::grammar::testing {
namespace {

// Follow-on errors that the first error explains are not reported (docs/language.md §10).
TEST(FollowOnErrors, AMisspeltKeywordIsNamedAndItsNameStillDeclared) {
  EXPECT_EQ(check("resource motor : effector;\nrobots cart has motor;\nskill push uses motor;\n"
                  "protocol p { agent a : cart runs push; }\n"),
            "2:1: expected a declaration, found `robots`; did you mean `robot`? [E0001]\n");
}

TEST(FollowOnErrors, ARelationWrittenBackwardsIsNamed) {
  EXPECT_EQ(check("resource m : effector;\nskill s uses m;\nclaim s =< s;\nclaim s => s;\n"),
            "3:10: expected a skill or protocol name in the claim, found `<`; did you mean `<=`? [E0001]\n"
            "4:10: expected a skill or protocol name in the claim, found `>`; did you mean `>=`? [E0001]\n");
}

TEST(FollowOnErrors, NoUnknownNamesAfterAnImportThatCannotBeRead) {
  EXPECT_EQ(
      check("import \"no-such-file.iinv\";\nskill go uses motor;\nrobot r has motor;\n", fs::temp_directory_path()),
      "1:8: cannot read imported file 'no-such-file.iinv' [E0101]\n");
}

// Forty agents on one robot short of one sensor: one E0514 naming them, not forty.
TEST(FollowOnErrors, AgentsShortOfTheSameResourceAreOneError) {
  std::string agents;
  for (int i = 0; i < 40; ++i) agents += (i ? ", " : "") + std::string("a") + std::to_string(i);
  EXPECT_EQ(check("resource eye : sensor;\nresource motor : effector;\nrobot blind has motor;\nskill look uses eye;\n"
                  "protocol watch { agent " +
                  agents + " : blind runs look; }\n"),
            "5:24: agents 'a0', 'a1', 'a2', 'a3' and 36 more need 'eye' but robot 'blind' has nothing that serves it "
            "[E0514]\n");
}

}  // namespace
}  // namespace iinv::grammar::testing
