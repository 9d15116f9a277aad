// Programs (docs/language.md §4): precedence, flattening, conditions, and the `;` continuation rule.
// Every expected tree is read off the §4 grammar by hand: `;` loosest, then `|`, then `until`, then the
// prefix forms, then atoms; `and` binds tighter than `or`; `else` goes to the nearest `if`.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace iinv::grammar::testing {
namespace {

TEST(Programs, SingleItemIsNotWrapped) {
  EXPECT_EQ(program("a"), "a");
  EXPECT_EQ(program("(a)"), "a");
  EXPECT_EQ(program("((a))"), "a");
  EXPECT_EQ(program("skip"), "skip");
  EXPECT_EQ(program("goto(corner)"), "goto(corner)");
}

TEST(Programs, SequenceIsLoosestThenParallelThenUntil) {
  EXPECT_EQ(program("a ; b | c until p"), "seq(a, par(b, until(c; [p])))");
  EXPECT_EQ(program("a | b ; c"), "seq(par(a, b), c)");
  EXPECT_EQ(program("a until p ; b | c"), "seq(until(a; [p]), par(b, c))");
  EXPECT_EQ(program("a | b until p | c"), "par(a, until(b; [p]), c)");
}

TEST(Programs, ChainsAreFlattenedIntoOneNaryNode) {
  EXPECT_EQ(program("a ; b ; c"), "seq(a, b, c)");
  EXPECT_EQ(program("a | b | c | d"), "par(a, b, c, d)");
  // Both operators are associative, so parenthesised operands of the same kind are spliced too.
  EXPECT_EQ(program("a ; (b ; c) ; d"), "seq(a, b, c, d)");
  EXPECT_EQ(program("(a | b) | c"), "par(a, b, c)");
  // ... but not across kinds.
  EXPECT_EQ(program("(a ; b) | c"), "par(seq(a, b), c)");
  EXPECT_EQ(program("a ; (b | c)"), "seq(a, par(b, c))");
}

TEST(Programs, PrefixFormsBindTighterThanUntil) {
  EXPECT_EQ(program("repeat a until c"), "until(repeat(a); [c])");
  EXPECT_EQ(program("repeat a ; b"), "seq(repeat(a), b)");
  EXPECT_EQ(program("repeat (a ; b)"), "repeat(seq(a, b))");
  EXPECT_EQ(program("repeat repeat a"), "repeat(repeat(a))");
  EXPECT_EQ(program("if p then a until q"), "until(if([p]; a); [q])");
  EXPECT_EQ(program("if p then a | b"), "par(if([p]; a), b)");
  EXPECT_EQ(program("if p then a else b ; c"), "seq(if([p]; a; b), c)");
  EXPECT_EQ(program("a | repeat b until p | c"), "par(a, until(repeat(b); [p]), c)");
}

TEST(Programs, ElseBelongsToTheNearestIf) {
  EXPECT_EQ(program("if p then if q then a else b"), "if([p]; if([q]; a; b))");
  EXPECT_EQ(program("if p then (if q then a) else b"), "if([p]; if([q]; a); b)");
  EXPECT_EQ(program("if p then a else if q then b else c"), "if([p]; a; if([q]; b; c))");
}

TEST(Programs, AndBindsTighterThanOr) {
  EXPECT_EQ(program("a until p and q or not r"), "until(a; [p & q | !r])");
  EXPECT_EQ(program("a until not p or q and r"), "until(a; [!p | q & r])");
  EXPECT_EQ(program("a until p and not q and r"), "until(a; [p & !q & r])");
  EXPECT_EQ(program("if end-of-face? or lost? then a"), "if([end-of-face? | lost?]; a)");
}

TEST(Programs, ConformanceShapes) {
  // Verbatim from conformance/calculus (case-501, case-510 and others).
  EXPECT_EQ(program("if not active-slip? then (prim-push | patrol | sweep) else (graze until active-slip?)"),
            "if([!active-slip?]; par(prim-push, patrol, sweep); until(graze; [active-slip?]))");
  EXPECT_EQ(program("repeat ((prim-push) until not end-of-face? and near?)"),
            "repeat(until(prim-push; [!end-of-face? & near?]))");
  EXPECT_EQ(program("prim-push until lost? | repeat track"), "par(until(prim-push; [lost?]), repeat(track))");
}

TEST(Programs, HyphenatedNamesAndArrowsSplit) {
  EXPECT_EQ(program("pusher-a ; end-of-face?"), "seq(pusher-a, end-of-face?)");
  EXPECT_EQ(program("repeat-x"), "repeat-x");  // a name, not `repeat x`
  EXPECT_EQ(program("if-ok"), "if-ok");
}

TEST(Programs, SemicolonBeforeAStatementKeywordEndsTheStatement) {
  auto p = parse_text("skill a = b ; c;\nskill d = e;\nresource r : sensor;");
  ASSERT_EQ(p->messages(), "");
  ASSERT_EQ(p->file.declarations.size(), 3u);
  EXPECT_EQ(show(*p->get<ast::SkillDecl>(0).body), "seq(b, c)");
  EXPECT_EQ(show(*p->get<ast::SkillDecl>(1).body), "e");
}

TEST(Programs, SemicolonInsideAProtocolBlock) {
  auto p = parse_text(
      "protocol q {\n"
      "  agent r : L runs a ; b;\n"
      "  uses x;\n"
      "  agent s : L runs repeat (a ; b) ; c;\n"
      "}\n");
  ASSERT_EQ(p->messages(), "");
  const auto& proto = p->get<ast::ProtocolDecl>(0);
  ASSERT_EQ(proto.items.size(), 3u);
  EXPECT_EQ(show(std::get<ast::AgentItem>(proto.items[0]).program), "seq(a, b)");
  EXPECT_TRUE(std::holds_alternative<ast::UsesItem>(proto.items[1]));
  EXPECT_EQ(show(std::get<ast::AgentItem>(proto.items[2]).program), "seq(repeat(seq(a, b)), c)");
}

TEST(Programs, ExpressionSpans) {
  auto p = parse_text("skill x = a ; (b | c) until p;");
  ASSERT_EQ(p->messages(), "");
  const ast::Expr& body = *p->get<ast::SkillDecl>(0).body;
  EXPECT_EQ(p->text(body.span), "a ; (b | c) until p");
  ASSERT_EQ(body.children.size(), 2u);
  EXPECT_EQ(p->text(body.children[0].span), "a");
  EXPECT_EQ(p->text(body.children[1].span), "(b | c) until p");
  EXPECT_EQ(p->text(body.children[1].children[0].span), "(b | c)");
  ASSERT_TRUE(body.children[1].condition);
  EXPECT_EQ(p->text(body.children[1].condition->span), "p");
}

TEST(Programs, DeepButAllowedNestingParses) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "(";
  text += "a";
  for (int i = 0; i < 100; ++i) text += ")";
  EXPECT_EQ(program(text), "a");
}

}  // namespace
}  // namespace iinv::grammar::testing
