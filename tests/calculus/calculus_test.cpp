// Demand laws, the provides closure, covers and signatures, channel matching: each on a hand example whose
// expected value is worked out from docs/language.md §5 in the comment beside it.
#include <gtest/gtest.h>

#include "calculus/channels.hpp"
#include "calculus/cover.hpp"
#include "calculus/demand.hpp"
#include "calculus/signature.hpp"

namespace iinv::calc {
namespace {

Resource make(std::string name, Kind kind, std::uint64_t cost = 1, std::vector<ResourceId> provides = {}) {
  Resource r;
  r.name = std::move(name);
  r.kind = kind;
  r.exclusive = kind == Kind::effector;
  r.cost = cost;
  r.provides = std::move(provides);
  return r;
}

Program skill(SkillId id) {
  Program p;
  p.op = Program::Op::skill;
  p.skill = id;
  return p;
}

Program node(Program::Op op, std::vector<Program> children) {
  Program p;
  p.op = op;
  p.children = std::move(children);
  return p;
}

Condition when(SkillId id, bool negated = false) { return Condition{{{Predicate{negated, id}}}}; }

// motor (exclusive), sonar, camera (shared); skills: drive uses 1 motor, scan uses sonar, look uses camera,
// turn uses 2 motor, near? uses sonar.
class DemandLaws : public ::testing::Test {
 protected:
  void SetUp() override {
    motor = resources.add(make("motor", Kind::effector));
    sonar = resources.add(make("sonar", Kind::sensor));
    camera = resources.add(make("camera", Kind::sensor));
    flat = resources.add(make("flat", Kind::mechanics));
    resources.close();
    drive = primitive("drive", {{motor, 1}});
    scan = primitive("scan", {{sonar, 1}});
    look = primitive("look", {{camera, 1}});
    turn = primitive("turn", {{motor, 2}});
    near = primitive("near?", {{sonar, 1}});
  }
  SkillId primitive(std::string name, ResourceCounts uses) {
    Skill s;
    s.name = std::move(name);
    s.uses = std::move(uses);
    return skills.add(std::move(s));
  }
  ResourceCounts demand(const Program& p, const ResourceCounts& body = {}) {
    return peak_demand(resources, skills, p, body).units;
  }

  ResourceTable resources;
  SkillTable skills;
  ResourceId motor{}, sonar{}, camera{}, flat{};
  SkillId drive{}, scan{}, look{}, turn{}, near{};
};

TEST_F(DemandLaws, SequenceIsPointwiseMax) {
  // drive ; turn: the body time-shares its motors, max(1, 2) = 2.
  EXPECT_EQ(demand(node(Program::Op::sequence, {skill(drive), skill(turn), skill(scan)})),
            (ResourceCounts{{motor, 2}, {sonar, 1}}));
}

TEST_F(DemandLaws, ParallelAddsExclusiveAndSharesTheRest) {
  // drive | turn | scan | scan: motors 1 + 2 = 3, one sonar serves both scans.
  EXPECT_EQ(demand(node(Program::Op::parallel, {skill(drive), skill(turn), skill(scan), skill(scan)})),
            (ResourceCounts{{motor, 3}, {sonar, 1}}));
}

TEST_F(DemandLaws, UntilIsParallelWithTheCondition) {
  Program p = node(Program::Op::until, {skill(drive)});
  p.condition = when(near, true);
  EXPECT_EQ(demand(p), (ResourceCounts{{motor, 1}, {sonar, 1}}));
  // turn until near?  =  turn | near?: one monitored predicate on a shared sonar.
  Program q = node(Program::Op::until, {skill(turn)});
  q.condition = when(near);
  EXPECT_EQ(demand(q), demand(node(Program::Op::parallel, {skill(turn), skill(near)})));
}

TEST_F(DemandLaws, IfIsTheMaxOfConditionAndBranches) {
  // if near? then turn else (drive | look): max({sonar}, {2 motor}, {motor, camera}).
  Program p = node(Program::Op::if_then_else, {skill(turn), node(Program::Op::parallel, {skill(drive), skill(look)})});
  p.condition = when(near);
  EXPECT_EQ(demand(p), (ResourceCounts{{motor, 2}, {sonar, 1}, {camera, 1}}));
}

TEST_F(DemandLaws, PredicatesOfOneConditionCombineAsParallel) {
  // A condition over two predicates on exclusive resources adds them: `p or q` monitors both at once.
  const SkillId pushing = primitive("pushing?", {{motor, 1}});
  const SkillId turning = primitive("turning?", {{motor, 1}});
  Program p = node(Program::Op::until, {Program{}});
  p.condition = Condition{{{Predicate{false, pushing}}, {Predicate{true, turning}}}};
  EXPECT_EQ(demand(p), (ResourceCounts{{motor, 2}}));
}

TEST_F(DemandLaws, RepeatIsTheBodyAndSkipIsNothing) {
  const Program body = node(Program::Op::parallel, {skill(drive), skill(scan)});
  EXPECT_EQ(demand(node(Program::Op::repeat, {body})), demand(body));
  EXPECT_TRUE(demand(Program{}).empty());
  EXPECT_EQ(demand(node(Program::Op::sequence, {Program{}, body})), demand(body));
  EXPECT_EQ(demand(node(Program::Op::parallel, {Program{}, body})), demand(body));
}

TEST_F(DemandLaws, CompositeSkillsUnfold) {
  Skill s;
  s.name = "patrol";
  s.composite = true;
  s.body = node(Program::Op::parallel, {skill(drive), skill(drive)});
  const SkillId patrol = skills.add(s);
  EXPECT_EQ(demand(skill(patrol)), (ResourceCounts{{motor, 2}}));
}

TEST_F(DemandLaws, DerivationReadsTopDownWithRepeatedSkillsAfterTheirDerivation) {
  // `scan until near? ; scan`: the evaluator derives near? (the condition), scan, then the until, then meets
  // scan again (memoised), then the sequence. Read top down: the sequence, its first part (the until, then
  // near? and scan in evaluation order), then its second part, the repeated scan, which must come after
  // scan's own derivation and say so.
  Program until = node(Program::Op::until, {skill(scan)});
  until.condition = when(near);
  const Program p = node(Program::Op::sequence, {until, skill(scan)});
  std::vector<DemandStep> trace;
  peak_demand(resources, skills, p, {}, &trace);
  std::vector<std::pair<std::string, int>> read;
  for (const DemandStep& s : top_down(trace)) read.emplace_back(s.expression, s.depth);
  const std::vector<std::pair<std::string, int>> expected = {
      {"scan until near? ; scan", 0}, {"scan until near?", 1}, {"near?", 2}, {"scan", 2}, {"scan", 1}};
  EXPECT_EQ(read, expected);
  const std::vector<DemandStep> steps = top_down(trace);
  EXPECT_EQ(steps[3].law, "its uses list (a primitive skill)");
  EXPECT_EQ(steps[4].law, "its derivation above");
}

TEST_F(DemandLaws, MechanicsRealizingASkillReplaceItsDemandOnThatBodyOnly) {
  resources.at(flat).realizes = turn;
  const Program p = node(Program::Op::parallel, {skill(turn), skill(scan)});
  const Demand on_flat = peak_demand(resources, skills, p, {{flat, 1}});
  EXPECT_EQ(on_flat.units, (ResourceCounts{{sonar, 1}}));
  EXPECT_EQ(on_flat.mechanics, (std::set<ResourceId>{flat}));
  EXPECT_EQ(demand(p), (ResourceCounts{{motor, 2}, {sonar, 1}}));
}

TEST(Provides, ClosureIsTransitiveAndCyclesAreHarmless) {
  // a provides b, b provides c, c provides a: every one serves every other; d only itself.
  ResourceTable t;
  t.add(make("a", Kind::sensor, 1, {1}));
  t.add(make("b", Kind::sensor, 1, {2}));
  t.add(make("c", Kind::sensor, 1, {0}));
  t.add(make("d", Kind::sensor, 1, {}));
  t.close();
  for (ResourceId s = 0; s < 3; ++s) {
    for (ResourceId d = 0; d < 3; ++d) EXPECT_TRUE(t.serves(s, d)) << s << " " << d;
    EXPECT_FALSE(t.serves(s, 3));
    EXPECT_FALSE(t.serves(3, s));
  }
  EXPECT_TRUE(t.serves(3, 3));
  EXPECT_EQ(t.servers_of(1), (std::vector<ResourceId>{0, 1, 2}));
}

TEST(Provides, ChainServesDownwardOnly) {
  // ring provides bumper provides contact: a ring serves a contact demand, a contact never a ring.
  ResourceTable t;
  const ResourceId contact = t.add(make("contact", Kind::sensor));
  const ResourceId bumper = t.add(make("bumper", Kind::sensor, 1, {contact}));
  const ResourceId ring = t.add(make("ring", Kind::sensor, 1, {bumper}));
  t.close();
  EXPECT_TRUE(t.serves(ring, contact));
  EXPECT_FALSE(t.serves(contact, ring));
  EXPECT_FALSE(t.serves(bumper, ring));
}

class Covers : public ::testing::Test {
 protected:
  void SetUp() override {
    contact = t.add(make("contact", Kind::sensor, 2));
    orientation = t.add(make("orientation", Kind::sensor, 2));
    bumper = t.add(make("bumper", Kind::sensor, 3, {contact, orientation}));
    zeta = t.add(make("zeta", Kind::sensor, 2, {contact, orientation}));
    alpha = t.add(make("alpha", Kind::sensor, 2, {contact, orientation}));
    motor = t.add(make("motor", Kind::effector, 1));
    t.close();
  }
  ResourceTable t;
  ResourceId contact{}, orientation{}, bumper{}, zeta{}, alpha{}, motor{};
};

TEST_F(Covers, ExclusiveNeedsItsOwnUnitsAndSharedUsesProvides) {
  const Demand d{{{motor, 2}, {contact, 1}}, {}};
  EXPECT_TRUE(covers(t, {{motor, 2}, {bumper, 1}}, d));
  EXPECT_FALSE(covers(t, {{motor, 1}, {bumper, 1}}, d));
  EXPECT_FALSE(covers(t, {{motor, 2}, {orientation, 1}}, d));
}

TEST_F(Covers, MinimalCoversOfTwoSharedDemands) {
  // {contact, orientation} is served by contact+orientation, or by any one of bumper, zeta, alpha.
  const Demand d{{{contact, 1}, {orientation, 1}}, {}};
  const CoverList list = minimal_covers(t, d, {});
  EXPECT_EQ(list.covers.size(), 4u);
  EXPECT_FALSE(list.capped);
  for (const Cover& c : list.covers) EXPECT_TRUE(covers(t, c, d));
}

TEST_F(Covers, SignatureTakesLeastCostThenFewestThenAlphabetical) {
  const Demand d{{{contact, 1}, {orientation, 1}}, {}};
  // Inventory with contact+orientation (cost 4, 2 instances) and bumper (cost 3): bumper wins on cost.
  SignatureCover s = signature_cover(t, d, {{contact, 1}, {orientation, 1}, {bumper, 1}});
  ASSERT_TRUE(s.cover);
  EXPECT_EQ(*s.cover, (Cover{{bumper, 1}}));
  EXPECT_TRUE(s.tied.empty());
  // zeta and alpha both cost 2 with one instance: the alphabetically first (alpha) is chosen, zeta is tied.
  s = signature_cover(t, d, {{zeta, 1}, {alpha, 1}, {bumper, 1}, {contact, 1}, {orientation, 1}});
  ASSERT_TRUE(s.cover);
  EXPECT_EQ(*s.cover, (Cover{{alpha, 1}}));
  EXPECT_EQ(s.tied, (std::vector<Cover>{{{zeta, 1}}}));
  // Sonar-like resources the demand never uses stay out of the signature.
  s = signature_cover(t, Demand{{{contact, 1}}, {}}, {{contact, 1}, {motor, 3}});
  EXPECT_EQ(*s.cover, (Cover{{contact, 1}}));
}

TEST_F(Covers, FewerInstancesBreakACostTie) {
  // A demand {contact, orientation, motor}; make contact and orientation cost 1 each would tie a cost-2
  // single instance. Here contact+orientation cost 4, zeta 2: zeta. With costs equal, fewer wins:
  ResourceTable u;
  const ResourceId c = u.add(make("c", Kind::sensor, 1));
  const ResourceId o = u.add(make("o", Kind::sensor, 1));
  const ResourceId both = u.add(make("zz-both", Kind::sensor, 2, {0, 1}));
  u.close();
  const SignatureCover s = signature_cover(u, Demand{{{c, 1}, {o, 1}}, {}}, {{c, 1}, {o, 1}, {both, 1}});
  ASSERT_TRUE(s.cover);
  EXPECT_EQ(*s.cover, (Cover{{both, 1}}));  // cost 2 either way; 1 instance beats 2, despite the name
  EXPECT_TRUE(s.tied.empty());
}

TEST_F(Covers, MissingDemandsAreNamed) {
  const SignatureCover s = signature_cover(t, Demand{{{motor, 2}, {contact, 1}}, {}}, {{motor, 1}, {orientation, 1}});
  EXPECT_FALSE(s.cover);
  EXPECT_EQ(s.missing, (std::vector<ResourceId>{contact, motor}));
}

Channel link(std::uint64_t bits, std::uint64_t multiplicity = 1) {
  Channel c;
  c.bits = bits;
  c.multiplicity = multiplicity;
  return c;
}

TEST(Channels, GreedyMatchesLargestFirstOnSmallestSufficient) {
  // A: 8, 4, 2 bits. B: 4, 8 bits. Best: 8->8, 4->4, 2 unmatched: 2 bits. (Putting 4 on 8 would leave 8.)
  const std::vector<Channel> a{link(2), link(8), link(4)};
  const std::vector<Channel> b{link(4), link(8)};
  const ChannelMatching m = match_channels(a, b);
  EXPECT_EQ(m.unmatched_bits, 2u);
  EXPECT_EQ(check_matching(a, b, m.assignments), std::optional<std::uint64_t>(2));
}

TEST(Channels, KindsDoNotMixAndMultiplicityCounts) {
  Channel cast = link(1);
  cast.kind = Channel::Kind::broadcast;
  // A: one broadcast of 1 bit, a link statement of 5 channels of 3 bits. B: 3 links of 3 bits.
  const std::vector<Channel> a{cast, link(3, 5)};
  const std::vector<Channel> b{link(3, 3)};
  const ChannelMatching m = match_channels(a, b);
  EXPECT_EQ(m.unmatched_bits, 1u + 2u * 3u);
}

TEST(Channels, InvalidMatchingsAreRejected) {
  const std::vector<Channel> a{link(4)};
  const std::vector<Channel> b{link(2), link(8)};
  EXPECT_FALSE(check_matching(a, b, {{0, 0, 1}}));  // too few bits
  EXPECT_FALSE(check_matching(a, b, {{0, 1, 2}}));  // over capacity
  EXPECT_FALSE(check_matching(a, b, {{0, 5, 1}}));  // no such channel
  EXPECT_EQ(check_matching(a, b, {}), std::optional<std::uint64_t>(4));
  EXPECT_EQ(check_matching(a, b, {{0, 1, 1}}), std::optional<std::uint64_t>(0));
}

}  // namespace
}  // namespace iinv::calc
