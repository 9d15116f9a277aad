// Declarations (docs/language.md §3, §6) and lexical rules (§2). The first test is the Pusher/Steerer spec.
#include <gtest/gtest.h>

#include <numbers>

#include "test_support.hpp"

namespace iinv::grammar::testing {
namespace {

// The Pusher/Steerer spec (specs/cornell.iinv; docs/language.md §1 shows it without sonar, odometry and clock).
const char* const cornell = R"(# cornell.iinv: resources, robots and skills of the Cornell mobile robots
resource translate-motor : effector;
resource rotate-motor    : effector;
resource contact         : sensor;                  # touching something?
resource orientation     : sensor;                  # relative angle to a face
resource bumper-8        : sensor provides contact, orientation;
resource sonar           : sensor;
resource odometry        : sensor;
resource path-info       : state bits 4096;
resource clock           : clock;
resource flat-bumper     : mechanics realizes align;   # line contact aligns passively

robot Lily  has translate-motor, rotate-motor, bumper-8, sonar, odometry, clock, path-info;
robot Tommy has translate-motor, rotate-motor, bumper-8, sonar, odometry, clock, path-info;
robot Camel has translate-motor, rotate-motor, flat-bumper, clock;

skill prim-push uses translate-motor;              # compliant push along the heading
skill align     uses rotate-motor, orientation;
skill steer     uses rotate-motor, path-info;

skill push-track = prim-push ; align;       # sequential composition   (equation 1)
skill Pusher     = prim-push | align;       # parallel composition     (equation 2)

protocol single-robot {
  agent r : Lily runs repeat (prim-push | (align ; steer));
}
protocol pusher-steerer {
  agent pusher  : Lily  runs repeat Pusher;
  agent steerer : Tommy runs repeat steer;
  couple pusher, steerer through object;    # synchronised by the task mechanics, no messages
}
protocol pusher-steerer-camel = pusher-steerer with pusher : Camel;

claim push-track =0 Pusher;                                        # equation 3: holds
claim pusher-steerer <=0 single-robot + rotate-motor minimal;      # holds, and +rotate-motor is the least addition
claim not pusher-steerer <=0 single-robot;                         # must be refuted
claim pusher-steerer-camel <=0 single-robot;                       # exact redistribution
)";

TEST(Declarations, CornellExampleParsesCompletely) {
  auto p = parse_text(cornell, "cornell.iinv");
  ASSERT_EQ(p->messages(), "");
  // 10 resources, 3 robots, 5 skills, 3 protocols, 4 claims.
  ASSERT_EQ(p->file.declarations.size(), 25u);

  const auto& bumper = p->get<ast::ResourceDecl>(4);
  EXPECT_EQ(bumper.name.text, "bumper-8");
  EXPECT_EQ(bumper.kind.text, "sensor");
  ASSERT_EQ(bumper.provides.size(), 1u);
  ASSERT_EQ(bumper.provides[0].size(), 2u);
  EXPECT_EQ(bumper.provides[0][1].text, "orientation");
  const auto& path_info = p->get<ast::ResourceDecl>(7);
  ASSERT_EQ(path_info.bits.size(), 1u);
  EXPECT_EQ(path_info.bits[0].first, 4096u);
  EXPECT_EQ(p->text(path_info.bits[0].second), "4096");
  const auto& clock = p->get<ast::ResourceDecl>(8);  // a kind name is not a keyword
  EXPECT_EQ(clock.name.text, "clock");
  EXPECT_EQ(clock.kind.text, "clock");
  const auto& flat = p->get<ast::ResourceDecl>(9);
  ASSERT_EQ(flat.realizes.size(), 1u);
  EXPECT_EQ(flat.realizes[0].text, "align");

  const auto& camel = p->get<ast::RobotDecl>(12);
  EXPECT_EQ(camel.name.text, "Camel");
  ASSERT_EQ(camel.inventory.size(), 4u);
  EXPECT_EQ(camel.inventory[2].name.text, "flat-bumper");
  EXPECT_EQ(camel.inventory[2].count, 1u);
  EXPECT_FALSE(camel.inventory[2].count_written);

  const auto& align = p->get<ast::SkillDecl>(14);
  EXPECT_FALSE(align.composite);
  ASSERT_EQ(align.uses.size(), 2u);
  EXPECT_EQ(align.uses[1].name.text, "orientation");
  const auto& push_track = p->get<ast::SkillDecl>(16);
  EXPECT_TRUE(push_track.composite);
  EXPECT_EQ(show(*push_track.body), "seq(prim-push, align)");
  EXPECT_EQ(show(*p->get<ast::SkillDecl>(17).body), "par(prim-push, align)");

  const auto& single = p->get<ast::ProtocolDecl>(18);
  EXPECT_EQ(single.name.text, "single-robot");
  ASSERT_EQ(single.items.size(), 1u);
  const auto& r = std::get<ast::AgentItem>(single.items[0]);
  EXPECT_EQ(r.names[0].name.text, "r");
  EXPECT_EQ(r.robot.text, "Lily");
  EXPECT_EQ(show(r.program), "repeat(par(prim-push, seq(align, steer)))");

  const auto& ps = p->get<ast::ProtocolDecl>(19);
  ASSERT_EQ(ps.items.size(), 3u);
  const auto& couple = std::get<ast::CoupleItem>(ps.items[2]);
  ASSERT_EQ(couple.agents.size(), 2u);
  EXPECT_EQ(couple.agents[1].text, "steerer");
  EXPECT_EQ(couple.object.text, "object");
  EXPECT_EQ(p->text(couple.span), "couple pusher, steerer through object;");

  const auto& alias = p->get<ast::ProtocolAlias>(20);
  EXPECT_EQ(alias.name.text, "pusher-steerer-camel");
  EXPECT_EQ(alias.base.text, "pusher-steerer");
  ASSERT_EQ(alias.rebinds.size(), 1u);
  EXPECT_EQ(alias.rebinds[0].first.text, "pusher");
  EXPECT_EQ(alias.rebinds[0].second.text, "Camel");

  const auto& eq = p->get<ast::ClaimDecl>(21);
  EXPECT_EQ(eq.relation, calc::Relation::equivalent);
  ASSERT_TRUE(eq.bits.has_value());
  EXPECT_EQ(*eq.bits, 0u);
  EXPECT_EQ(p->text(eq.relation_span), "=0");
  const auto& minimal = p->get<ast::ClaimDecl>(22);
  EXPECT_EQ(minimal.relation, calc::Relation::reduces);
  ASSERT_EQ(minimal.additions.size(), 1u);
  EXPECT_EQ(minimal.additions[0].name.text, "rotate-motor");
  EXPECT_EQ(p->text(minimal.additions_span), "+ rotate-motor");
  EXPECT_TRUE(minimal.minimal);
  EXPECT_EQ(p->text(minimal.minimal_span), "minimal");
  const auto& refuted = p->get<ast::ClaimDecl>(23);
  EXPECT_TRUE(refuted.negated);
  EXPECT_FALSE(refuted.minimal);
  EXPECT_TRUE(refuted.additions.empty());
  EXPECT_EQ(p->text(refuted.span), "claim not pusher-steerer <=0 single-robot;");
}

TEST(Declarations, NameSpansAreExactlyTheIdentifier) {
  auto p = parse_text("resource   end-of-face?\t: sensor;  # c\nrobot R has 2 a,b;");
  ASSERT_EQ(p->messages(), "");
  const auto& res = p->get<ast::ResourceDecl>(0);
  EXPECT_EQ(res.name.span.begin, 11u);
  EXPECT_EQ(res.name.span.end, 23u);
  EXPECT_EQ(p->text(res.name.span), "end-of-face?");
  EXPECT_EQ(p->text(res.kind.span), "sensor");
  EXPECT_EQ(p->text(res.span), "resource   end-of-face?\t: sensor;");
  const auto& robot = p->get<ast::RobotDecl>(1);
  EXPECT_EQ(p->text(robot.inventory[0].span), "2 a");
  EXPECT_EQ(p->text(robot.inventory[0].name.span), "a");
  EXPECT_EQ(robot.inventory[0].count, 2u);
  EXPECT_TRUE(robot.inventory[0].count_written);
  EXPECT_EQ(p->text(robot.inventory[1].name.span), "b");
}

TEST(Declarations, ResourceAttributesInAnyOrderKeepEveryOccurrence) {
  auto p = parse_text("resource r : sensor cost 3 shared bits 8 cost 0 exclusive provides a, b provides c realizes s;");
  ASSERT_EQ(p->messages(), "");
  const auto& r = p->get<ast::ResourceDecl>(0);
  ASSERT_EQ(r.sharing.size(), 2u);
  EXPECT_EQ(r.sharing[0].text, "shared");
  EXPECT_EQ(r.sharing[1].text, "exclusive");
  EXPECT_EQ(p->text(r.sharing[1].span), "exclusive");
  ASSERT_EQ(r.cost.size(), 2u);
  EXPECT_EQ(r.cost[0].first, 3u);
  EXPECT_EQ(r.cost[1].first, 0u);
  ASSERT_EQ(r.bits.size(), 1u);
  EXPECT_EQ(r.provides.size(), 2u);
  EXPECT_EQ(r.realizes.size(), 1u);
}

TEST(Declarations, PermissiveWhereElabJudges) {
  // Unknown kinds, `uses 2` of anything, additions on `=`: all syntax, all for elab to judge.
  auto p = parse_text(
      "resource motor : effecter;\nskill look uses 2 sonar;\nclaim go =0 go + motor minimal;\n"
      "claim a >= b + 2 c, d;");
  ASSERT_EQ(p->messages(), "");
  EXPECT_EQ(p->get<ast::ResourceDecl>(0).kind.text, "effecter");
  EXPECT_EQ(p->text(p->get<ast::ResourceDecl>(0).kind.span), "effecter");
  EXPECT_EQ(p->get<ast::SkillDecl>(1).uses[0].count, 2u);
  EXPECT_EQ(p->get<ast::ClaimDecl>(2).additions.size(), 1u);
  const auto& ge = p->get<ast::ClaimDecl>(3);
  EXPECT_EQ(ge.relation, calc::Relation::reduced_by);
  EXPECT_FALSE(ge.bits.has_value());
  EXPECT_EQ(ge.additions[0].count, 2u);
  EXPECT_EQ(p->text(ge.additions_span), "+ 2 c, d");
}

TEST(Declarations, SkillWithLabelParameter) {
  auto p = parse_text("skill goto(position) uses odometry, translate-motor;\nskill s = goto(corner) ; goto(home);");
  ASSERT_EQ(p->messages(), "");
  const auto& g = p->get<ast::SkillDecl>(0);
  ASSERT_TRUE(g.parameter);
  EXPECT_EQ(g.parameter->text, "position");
  EXPECT_EQ(show(*p->get<ast::SkillDecl>(1).body), "seq(goto(corner), goto(home))");
}

TEST(Declarations, LinksWithSegmentsAndFanOut) {
  auto p = parse_text(
      "protocol q {\n"
      "  agent x1, lead, pusher-a, host : L runs a;\n"
      "  agent cell[7000] : actuator runs a;\n"
      "  link x1 -> lead, lead -> pusher-a, host -> x1 : cmd bits 4;\n"
      "  link x1 -> lead, pusher-a, host : token bits 8;\n"
      "  link host <-> cell : sync;\n"
      "  broadcast host -> cell, x1 : pose bits 32;\n"
      "  uses planner, 2 camera;\n"
      "}\n");
  ASSERT_EQ(p->messages(), "");
  const auto& q = p->get<ast::ProtocolDecl>(0);
  ASSERT_EQ(q.items.size(), 7u);
  const auto& agents = std::get<ast::AgentItem>(q.items[0]);
  EXPECT_EQ(agents.names.size(), 4u);
  const auto& array = std::get<ast::AgentItem>(q.items[1]);
  EXPECT_EQ(array.names[0].name.text, "cell");
  EXPECT_EQ(array.names[0].array_size, 7000u);
  EXPECT_EQ(p->text(array.names[0].span), "cell[7000]");

  const auto& chain = std::get<ast::LinkItem>(q.items[2]);
  ASSERT_EQ(chain.segments.size(), 3u);
  EXPECT_EQ(chain.segments[1].from.text, "lead");
  ASSERT_EQ(chain.segments[1].to.size(), 1u);
  EXPECT_EQ(chain.segments[1].to[0].text, "pusher-a");
  EXPECT_EQ(chain.segments[2].from.text, "host");
  EXPECT_EQ(chain.label.text, "cmd");
  EXPECT_EQ(chain.bits, 4u);

  const auto& fan = std::get<ast::LinkItem>(q.items[3]);
  ASSERT_EQ(fan.segments.size(), 1u);
  ASSERT_EQ(fan.segments[0].to.size(), 3u);
  EXPECT_EQ(fan.segments[0].to[2].text, "host");
  EXPECT_EQ(p->text(fan.segments[0].span), "x1 -> lead, pusher-a, host");

  const auto& both = std::get<ast::LinkItem>(q.items[4]);
  EXPECT_TRUE(both.segments[0].both_ways);
  EXPECT_FALSE(both.bits.has_value());
  EXPECT_FALSE(chain.segments[0].both_ways);

  const auto& cast = std::get<ast::BroadcastItem>(q.items[5]);
  EXPECT_EQ(cast.from.text, "host");
  EXPECT_EQ(cast.to.size(), 2u);
  EXPECT_EQ(cast.bits, 32u);
  const auto& uses = std::get<ast::UsesItem>(q.items[6]);
  EXPECT_EQ(uses.resources[1].count, 2u);
}

TEST(Declarations, ArrowNeedsNoSpaces) {
  auto p = parse_text("protocol q { link A->B,C<->D : l; }");
  ASSERT_EQ(p->messages(), "");
  const auto& link = std::get<ast::LinkItem>(p->get<ast::ProtocolDecl>(0).items[0]);
  ASSERT_EQ(link.segments.size(), 2u);
  EXPECT_EQ(link.segments[0].from.text, "A");
  EXPECT_EQ(link.segments[0].to[0].text, "B");
  EXPECT_TRUE(link.segments[1].both_ways);
}

TEST(Declarations, UnitsAreConvertedToSi) {
  auto p = parse_text(
      "scenario s {\n"
      "  width 58 cm;\n"
      "  turn 90 deg;\n"
      "  force 10 uN;\n"
      "  mix -1.5e3 mm 2 kg 250 g 20ms 3 s 4 N 7 um 1 rad 2 m 9;\n"
      "  speed 0.1 .. 0.5 m;\n"
      "  gap -5 .. 0 cm 1 mm .. 2 cm;\n"
      "  mode fast;\n"
      "  log \"out.csv\";\n"
      "}\n");
  ASSERT_EQ(p->messages(), "");
  const auto& s = p->get<ast::ScenarioDecl>(0);
  ASSERT_EQ(s.entries.size(), 8u);
  EXPECT_DOUBLE_EQ(s.entries[0].values[0].low.value, 0.58);
  EXPECT_EQ(s.entries[0].values[0].low.written, 58);
  EXPECT_EQ(s.entries[0].values[0].low.unit, "cm");
  EXPECT_EQ(p->text(s.entries[0].values[0].low.span), "58 cm");
  EXPECT_DOUBLE_EQ(s.entries[1].values[0].low.value, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s.entries[2].values[0].low.value, 1e-5);
  const auto& mix = s.entries[3].values;
  ASSERT_EQ(mix.size(), 10u);
  EXPECT_DOUBLE_EQ(mix[0].low.value, -1.5);  // -1.5e3 mm
  EXPECT_DOUBLE_EQ(mix[1].low.value, 2);
  EXPECT_DOUBLE_EQ(mix[2].low.value, 0.25);
  EXPECT_DOUBLE_EQ(mix[3].low.value, 0.02);
  EXPECT_DOUBLE_EQ(mix[4].low.value, 3);
  EXPECT_DOUBLE_EQ(mix[5].low.value, 4);
  EXPECT_DOUBLE_EQ(mix[6].low.value, 7e-6);
  EXPECT_DOUBLE_EQ(mix[7].low.value, 1);
  EXPECT_DOUBLE_EQ(mix[8].low.value, 2);
  EXPECT_EQ(mix[9].low.unit, "");
  EXPECT_DOUBLE_EQ(mix[9].low.value, 9);
  const auto& range = s.entries[4].values[0];
  EXPECT_EQ(range.kind, ast::ScenarioValue::Kind::range);
  EXPECT_DOUBLE_EQ(range.low.value, 0.1);
  EXPECT_EQ(range.low.unit, "m");  // a unit written once, after the high end, applies to both ends
  EXPECT_DOUBLE_EQ(range.high.value, 0.5);
  EXPECT_EQ(p->text(range.span), "0.1 .. 0.5 m");
  const auto& gap = s.entries[5].values;
  ASSERT_EQ(gap.size(), 2u);
  EXPECT_DOUBLE_EQ(gap[0].low.value, -0.05);
  EXPECT_DOUBLE_EQ(gap[0].high.value, 0);
  EXPECT_DOUBLE_EQ(gap[1].low.value, 0.001);  // its own unit wins
  EXPECT_DOUBLE_EQ(gap[1].high.value, 0.02);
  EXPECT_EQ(s.entries[6].values[0].kind, ast::ScenarioValue::Kind::name);
  EXPECT_EQ(s.entries[6].values[0].name.text, "fast");
  EXPECT_EQ(s.entries[7].values[0].kind, ast::ScenarioValue::Kind::string);
  EXPECT_EQ(s.entries[7].values[0].name.text, "out.csv");
}

TEST(Declarations, RangeWithoutSpaces) {
  auto p = parse_text("scenario s { seeds 1..20; }");
  ASSERT_EQ(p->messages(), "");
  const auto& v = p->get<ast::ScenarioDecl>(0).entries[0].values[0];
  EXPECT_EQ(v.kind, ast::ScenarioValue::Kind::range);
  EXPECT_EQ(v.low.value, 1);
  EXPECT_EQ(v.high.value, 20);
}

TEST(Declarations, PartImportAndSimulationClaim) {
  auto p = parse_text(
      "import \"other.iinv\";\n"
      "part tri { polygon (0, 0), (10 cm, 0 mm), (0, 1e1 mm); }\n"
      "claim A ~ B by simulation push { trials 10; noise 0.5 mm; };\n"
      "claim not A ~ B by simulation push;\n");
  ASSERT_EQ(p->messages(), "");
  const auto& imp = p->get<ast::Import>(0);
  EXPECT_EQ(imp.path, "other.iinv");
  EXPECT_EQ(p->text(imp.path_span), "\"other.iinv\"");
  const auto& tri = p->get<ast::PartDecl>(1);
  ASSERT_EQ(tri.polygon.size(), 3u);
  EXPECT_DOUBLE_EQ(tri.polygon[1].x.value, 0.1);
  EXPECT_DOUBLE_EQ(tri.polygon[2].y.value, 0.01);
  const auto& sim = p->get<ast::ClaimDecl>(2);
  EXPECT_TRUE(sim.by_simulation);
  EXPECT_EQ(sim.lhs.text, "A");
  EXPECT_EQ(sim.rhs.text, "B");
  EXPECT_EQ(sim.scenario->text, "push");
  ASSERT_EQ(sim.overrides.size(), 2u);
  EXPECT_EQ(sim.overrides[1].key.text, "noise");
  EXPECT_EQ(p->text(sim.relation_span), "~");
  const auto& plain = p->get<ast::ClaimDecl>(3);
  EXPECT_TRUE(plain.negated);
  EXPECT_TRUE(plain.by_simulation);
  EXPECT_TRUE(plain.overrides.empty());
}

TEST(Declarations, CommentsAnywhere) {
  auto p = parse_text("# head\nresource # mid\n r # x\n : # y\n sensor # z\n ; # end");
  ASSERT_EQ(p->messages(), "");
  ASSERT_EQ(p->file.declarations.size(), 1u);
  EXPECT_EQ(p->text(p->get<ast::ResourceDecl>(0).name.span), "r");
}

TEST(Declarations, EmptyInputs) {
  EXPECT_TRUE(parse_text("")->file.declarations.empty());
  auto p = parse_text("  \n# only a comment");
  EXPECT_EQ(p->messages(), "");
  EXPECT_TRUE(p->file.declarations.empty());
  auto empty_block = parse_text("protocol p { }\nscenario s { }");
  EXPECT_EQ(empty_block->messages(), "");
  EXPECT_EQ(empty_block->file.declarations.size(), 2u);
}

// Each kind's list is reserved from a count of the statements that start with its word, so a large spec's
// lists hold no room to spare (the counts below are read off the text).
TEST(Declarations, EachKindsListIsReservedForItsStatements) {
  auto p = parse_text(
      "resource m : effector;\nresource s : sensor;  # a ';' in a comment: ; ;\nrobot R has m, s;\n"
      "skill a uses m;\nprotocol one { agent x : R runs a; agent y : R runs a; }\n"
      "protocol two = one with x : R;\nclaim one <= two;\nclaim one ~ two by simulation w { seed 1; };\n");
  ASSERT_EQ(p->messages(), "");
  const auto& d = p->file.declarations;
  ASSERT_EQ(d.size(), 8u);
  EXPECT_EQ(d.of<ast::ResourceDecl>().size(), 2u);
  EXPECT_EQ(d.of<ast::ResourceDecl>().capacity(), 2u);
  EXPECT_EQ(d.of<ast::RobotDecl>().capacity(), 1u);
  EXPECT_EQ(d.of<ast::SkillDecl>().capacity(), 1u);
  EXPECT_EQ(d.of<ast::ProtocolDecl>().capacity(), 1u);   // `protocol NAME {`
  EXPECT_EQ(d.of<ast::ProtocolAlias>().capacity(), 1u);  // `protocol NAME = ...`
  EXPECT_EQ(d.of<ast::ClaimDecl>().size(), 2u);
  EXPECT_EQ(d.of<ast::ClaimDecl>().capacity(), 2u);
  // The order written, across the kinds.
  EXPECT_NE(d.get_if<ast::RobotDecl>(2), nullptr);
  EXPECT_NE(d.get_if<ast::ProtocolAlias>(5), nullptr);
  EXPECT_EQ(d.get_if<ast::ClaimDecl>(5), nullptr);
}

}  // namespace
}  // namespace iinv::grammar::testing
