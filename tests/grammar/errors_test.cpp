// Syntax errors: messages at the offending token, recovery to the next statement, and robustness on
// hostile input (binary bytes, unterminated strings, very deep nesting). Columns are counted by hand.
#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace iinv::grammar::testing {
namespace {

TEST(Errors, SeveralErrorsInOneFileAreAllReported) {
  auto p = parse_text(
      "resource a : ;\n"                     // 1: no kind, col 14
      "resource b : sensor;\n"               // 2: fine
      "skill repeat uses b;\n"               // 3: reserved word, col 7
      "robot R has b\n"                      // 4: lost its `;` (after col 13), kept
      "claim x <= y;\n"                      // 5: fine
      "protocol p { agent r : R runs ; }\n"  // 6: no program, col 31; `p` is kept, without the item
      "skill ok uses b;\n");                 // 7: fine
  EXPECT_EQ(p->messages(),
            "1:14: expected a resource kind in the resource declaration, found `;` [E0001]\n"
            "3:7: `repeat` is a reserved word and cannot be used as a skill name in the skill declaration "
            "[E0002]\n"
            "4:14: expected ';' after the robot declaration, found the reserved word `claim` [E0001]\n"
            "6:31: expected a program in the agent item, found `;` [E0001]\n");
  ASSERT_EQ(p->file.declarations.size(), 5u);
  EXPECT_EQ(p->get<ast::ResourceDecl>(0).name.text, "b");
  EXPECT_EQ(p->get<ast::RobotDecl>(1).name.text, "R");
  EXPECT_EQ(p->get<ast::ClaimDecl>(2).lhs.text, "x");
  EXPECT_TRUE(p->get<ast::ProtocolDecl>(3).items.empty());
  EXPECT_EQ(p->get<ast::SkillDecl>(4).name.text, "ok");
}

TEST(Errors, MissingSemicolonNamesTheStatement) {
  auto p = parse_text("resource a : sensor\nresource b : sensor;");
  // At the end of `sensor` (line 1, columns 14-19), where the ';' belongs.
  EXPECT_EQ(p->messages(),
            "1:20: expected ';' after the resource declaration, found the reserved word `resource` [E0001]\n");
  ASSERT_EQ(p->file.declarations.size(), 2u);
  EXPECT_EQ(p->get<ast::ResourceDecl>(0).name.text, "a");
  EXPECT_EQ(p->get<ast::ResourceDecl>(1).name.text, "b");
}

// Regression: a declaration that lost its ';' was dropped, so every later use of its name was reported
// as unknown. It is kept now, and the one error points where the ';' belongs, with a help line.
TEST(Errors, MissingSemicolonBeforeADeclarationKeepsTheDeclaration) {
  auto p = parse_text(
      "resource motor : effector   # the drive\n"  // `effector` ends at column 25
      "robot r has motor;\n"
      "skill go uses motor\n"  // `motor` ends at column 19
      "claim go <= go");       // end of file: `go` ends at column 15
  EXPECT_EQ(p->messages(),
            "1:26: expected ';' after the resource declaration, found the reserved word `robot` [E0001]\n"
            "3:20: expected ';' after the skill declaration, found the reserved word `claim` [E0001]\n"
            "4:15: expected ';' after the claim, found end of file [E0001]\n");
  ASSERT_EQ(p->diags.items().size(), 3u);
  EXPECT_EQ(p->diags.items()[0].help.value_or(""), "add ';' after `effector`");
  EXPECT_EQ(p->diags.items()[1].help.value_or(""), "add ';' after `motor`");
  EXPECT_EQ(p->diags.items()[2].help.value_or(""), "add ';' after `go`");
  EXPECT_EQ(p->text(p->diags.items()[0].span), "");  // a point: between `effector` and the comment
  ASSERT_EQ(p->file.declarations.size(), 4u);
  EXPECT_EQ(p->get<ast::ResourceDecl>(0).kind.text, "effector");
  EXPECT_EQ(p->get<ast::RobotDecl>(1).name.text, "r");
  EXPECT_EQ(p->get<ast::SkillDecl>(2).uses.size(), 1u);
  EXPECT_EQ(p->get<ast::ClaimDecl>(3).rhs.text, "go");
}

TEST(Errors, MissingSemicolonInAProtocolKeepsTheItem) {
  auto p = parse_text(
      "protocol p {\n"
      "  agent a : R runs x\n"      // before `link`: column 21
      "  link a -> b : l bits 2\n"  // before `}`: column 25
      "}\n"
      "protocol q = p with a : S\n"  // before `claim`: column 26
      "claim q <= p;");
  EXPECT_EQ(p->messages(),
            "2:21: expected ';' after the agent item, found the reserved word `link` [E0001]\n"
            "3:25: expected ';' after the link, found `}` [E0001]\n"
            "5:26: expected ';' after the protocol declaration, found the reserved word `claim` [E0001]\n");
  ASSERT_EQ(p->file.declarations.size(), 3u);
  EXPECT_EQ(p->get<ast::ProtocolDecl>(0).items.size(), 2u);
  EXPECT_EQ(p->get<ast::ProtocolAlias>(1).rebinds.size(), 1u);
}

TEST(Errors, MissingSemicolonBeforeAnythingElseStillFails) {
  // `b` may be a misspelt keyword or a stray word: nothing says the statement ended, so it is dropped.
  auto p = parse_text("robot r has a b;\nskill s uses a;");
  EXPECT_EQ(p->messages(), "1:15: expected ';' after the robot declaration, found `b` [E0001]\n");
  ASSERT_EQ(p->file.declarations.size(), 1u);
  EXPECT_EQ(p->get<ast::SkillDecl>(0).name.text, "s");
}

TEST(Errors, RecoveryInsideABlockSkipsOneItem) {
  auto p = parse_text(
      "protocol p {\n"
      "  agent r : R runs a;\n"
      "  link r => s : x;\n"      // 3:10
      "  agent s : R runs (b;\n"  // 4:22
      "  couple r, s through box;\n"
      "}\n"
      "skill c uses d;\n"
      "scenario s { a 1; b 2 ..; c \"x\"; }\n"  // 8:25
      "skill e uses f;\n");
  EXPECT_EQ(p->messages(),
            "3:10: expected '->' or '<->' in the link, found `=` [E0001]\n"
            "4:22: expected ')' in the agent item, found `;` [E0001]\n"
            "8:25: expected a number in the scenario entry, found `;` [E0001]\n");
  ASSERT_EQ(p->file.declarations.size(), 4u);
  const auto& proto = p->get<ast::ProtocolDecl>(0);
  ASSERT_EQ(proto.items.size(), 2u);  // the good agent and the couple
  EXPECT_TRUE(std::holds_alternative<ast::CoupleItem>(proto.items[1]));
  EXPECT_EQ(p->text(proto.span).substr(0, 12), "protocol p {");
  EXPECT_EQ(p->get<ast::SkillDecl>(1).name.text, "c");
  const auto& scenario = p->get<ast::ScenarioDecl>(2);
  ASSERT_EQ(scenario.entries.size(), 2u);
  EXPECT_EQ(scenario.entries[1].key.text, "c");
  EXPECT_EQ(p->get<ast::SkillDecl>(3).name.text, "e");
}

TEST(Errors, BlockThatLostItsClosingBrace) {
  auto p = parse_text("protocol p {\n  agent r : R runs a;\nskill c uses d;\n");
  EXPECT_EQ(p->messages(),
            "3:1: expected a protocol item (agent, uses, link, broadcast, couple) or '}' in the protocol "
            "declaration, found the reserved word `skill` [E0001]\n");
  ASSERT_EQ(p->file.declarations.size(), 1u);
  EXPECT_EQ(p->get<ast::SkillDecl>(0).name.text, "c");
}

TEST(Errors, MessagesForCommonMistakes) {
  EXPECT_EQ(parse_text("skill a b;")->messages(),
            "1:9: expected `uses` or '=' in the skill declaration, found `b` [E0001]\n");
  EXPECT_EQ(parse_text("claim a < b;")->messages(),
            "1:9: expected a relation ('<=', '=', '>=' or '~') in the claim, found `<` [E0001]\n");
  EXPECT_EQ(parse_text("skill a = if p b;")->messages(),
            "1:16: expected `then` in the skill declaration, found `b` [E0001]\n");
  EXPECT_EQ(parse_text("skill a = (b ; c;")->messages(),
            "1:17: expected ')' in the skill declaration, found `;` [E0001]\n");
  EXPECT_EQ(parse_text("protocol p { agent r : R runs a; ")->messages(),
            "1:34: expected a protocol item (agent, uses, link, broadcast, couple) or '}' in the protocol "
            "declaration, found end of file [E0001]\n");
  EXPECT_EQ(parse_text("resource a : sensor bitz 4;")->messages(),
            "1:21: expected ';' after the resource declaration, found `bitz` [E0001]\n");
  EXPECT_EQ(parse_text("resource if : sensor;")->messages(),
            "1:10: `if` is a reserved word and cannot be used as a resource name in the resource "
            "declaration [E0002]\n");
  EXPECT_EQ(parse_text("robot R has 2 sonar, ;")->messages(),
            "1:22: expected a resource name in the robot declaration, found `;` [E0001]\n");
}

TEST(Errors, DeclarationKeywordUsedAsANameIsOneError) {
  auto p = parse_text("claim a <= skill;\nprotocol q { couple a, b through part; }\nskill c uses d;");
  EXPECT_EQ(p->messages(),
            "1:12: `skill` is a reserved word and cannot be used as a skill or protocol name in the claim "
            "[E0002]\n"
            "2:34: `part` is a reserved word and cannot be used as an object name in the couple item [E0002]\n");
  ASSERT_EQ(p->file.declarations.size(), 2u);
  EXPECT_TRUE(p->get<ast::ProtocolDecl>(0).items.empty());
  EXPECT_EQ(p->get<ast::SkillDecl>(1).name.text, "c");
}

TEST(Errors, StatementThatStartsWithNoKeyword) {
  auto p = parse_text("agent r : R runs a;\nfoo bar;\n}\nskill a uses b;");
  EXPECT_EQ(p->messages(),
            "1:1: expected a declaration, found the reserved word `agent` [E0001]\n"
            "2:1: expected a declaration, found `foo` [E0001]\n"
            "3:1: expected a declaration, found `}` [E0001]\n");
  ASSERT_EQ(p->diags.items().size(), 3u);
  EXPECT_EQ(p->diags.items()[0].help, "`agent` items go inside `protocol NAME { ... }`");
  ASSERT_EQ(p->file.declarations.size(), 1u);
}

TEST(Errors, UnterminatedStringsAndComments) {
  EXPECT_EQ(parse_text("import \"lib.iinv;\nskill a uses b;")->messages(), "1:8: unterminated string [E0004]\n");
  auto p = parse_text("import \"lib.iinv;\nskill a uses b;");
  EXPECT_EQ(p->file.declarations.size(), 1u);  // recovery resumes at `skill`
  EXPECT_EQ(parse_text("import \"abc")->messages(), "1:8: unterminated string [E0004]\n");
  EXPECT_EQ(parse_text("skill a uses b; # no newline at the end")->messages(), "");
}

TEST(Errors, NumbersTooLarge) {
  EXPECT_EQ(parse_text("resource r : state bits 18446744073709551616;")->messages(),
            "1:25: number too large [E0005]\n");
  EXPECT_EQ(parse_text("resource r : state bits 18446744073709551615;")->messages(), "");
  EXPECT_EQ(parse_text("scenario s { x 1e999; }")->messages(), "1:16: number too large [E0005]\n");
}

TEST(Errors, DeepNestingIsReportedNotRecursed) {
  for (const char* open : {"(", "repeat ", "if p then "}) {
    std::string text = "skill a = ";
    for (int i = 0; i < 100000; ++i) text += open;
    text += "b;\nskill c uses d;";
    auto p = parse_text(text);
    ASSERT_EQ(p->diags.items().size(), 1u) << open;
    EXPECT_EQ(p->diags.items()[0].code, "E0003") << open;
    ASSERT_EQ(p->file.declarations.size(), 1u) << open;
    EXPECT_EQ(p->get<ast::SkillDecl>(0).name.text, "c");
  }
}

TEST(Errors, LongFlatProgramsAreFine) {
  std::string text = "skill a = b";
  for (int i = 0; i < 20000; ++i) text += " ; b | c";
  text += ";";
  auto p = parse_text(text);
  EXPECT_EQ(p->messages(), "");
  EXPECT_EQ(p->get<ast::SkillDecl>(0).body->children.size(), 20001u);
}

TEST(Errors, BinaryGarbageGivesErrorsButNoCrash) {
  auto p = parse_text(std::string("\x00\xff\xfe skill \x01;\x80", 12));
  EXPECT_TRUE(p->diags.has_errors());
  EXPECT_EQ(p->diags.items()[0].message, "expected a declaration, found the byte 0x00");
  // Seeded, so a failure repeats; the alphabet mixes the language's own tokens with raw bytes.
  std::mt19937 random(20240601);
  const std::vector<std::string> pieces = {
      "skill", "a", "=",  ";", "(",  ")", "{",  "}",        "repeat", "if", "then", "else", "until", "|",  "->", "<->",
      ",",     ":", "\"", "#", "\n", "1", "..", "protocol", "claim",  "<=", "+",    "cm",   "\xff",  "\0", " "};
  for (int round = 0; round < 300; ++round) {
    std::string text;
    const int length = static_cast<int>(random() % 60);
    for (int i = 0; i < length; ++i) text += pieces[random() % pieces.size()] + (random() % 2 ? " " : "");
    auto q = parse_text(text);
    for (const auto& d : q->diags.items()) {
      EXPECT_LE(d.span.begin, text.size());
      EXPECT_LE(d.span.end, text.size());
      EXPECT_FALSE(d.message.empty());
    }
  }
}

TEST(Errors, ManyErrorsAreCapped) {
  std::string text;
  for (int i = 0; i < 500; ++i) text += "x;\n";
  auto p = parse_text(text);
  EXPECT_EQ(p->diags.items().size(), 101u);
  EXPECT_EQ(p->diags.items().back().code, "E0006");
}

}  // namespace
}  // namespace iinv::grammar::testing
