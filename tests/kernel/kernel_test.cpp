// Corrupted certificates and the Rejection each must give. The specs are small enough to reason about by
// hand; every expected count below is derived in the comment next to it.
#include <gtest/gtest.h>

#include "codec/certificate_json.hpp"
#include "driver/check.hpp"
#include "kernel/kernel.hpp"

namespace iinv::kernel {
namespace {

using nlohmann::json;

// Agent a senses `s`; agent b senses `s` while it rolls (a wheel). `p` and `q` each provide `s`. B (`one`)
// offers a single `p` and a wheel, so A needs one addition: one of the two takes `q` or `s` (or another
// `p`). Groups: a {s}, b {s, wheel}. Covers are sorted by resource id (s=0, p=1, q=2, wheel=3):
// a: {s}, {p}, {q};  b: {s, wheel}, {p, wheel}, {q, wheel}.
// Counting alone sees the one free `p` from each group separately, so the refutation needs a split.
constexpr const char* two_sensing_agents = R"(
resource s : sensor;
resource p : sensor provides s;
resource q : sensor provides s;
resource wheel : effector;
robot Rs has s, 2 wheel;
robot Rp has p, wheel;
skill sense uses s;
skill roll uses wheel;
protocol two { agent a : Rs runs sense; agent b : Rs runs sense | roll; link a -> b : ping bits 3; }
protocol one { agent c : Rp runs sense | roll; link c -> c : ping bits 4; }
protocol rolling { agent a : Rs runs roll | roll | sense; }
claim not two <= one;
claim two <= one + q;
claim two <= one + q minimal;
claim not rolling <= one;
)";

struct Decided {
  driver::CheckedProgram program;
  const prover::ClaimResult& claim(std::size_t i) const { return program.claims.at(i).result; }
};

Decided decide(const std::string& text) {
  Decided d{driver::load_text("kernel_test.iinv", text)};
  EXPECT_FALSE(d.program.input_errors());
  driver::decide_all(d.program, prover::ProverOptions{});
  return d;
}

// Round-trips through JSON, the way `iinv verify` reads a saved certificate, and checks it.
KernelResult check_json(const json& j) {
  auto read = codec::certificate_from_json(j);
  if (std::holds_alternative<std::string>(read)) return {Rejection::malformed, std::get<std::string>(read)};
  return check_certificate(std::get<Certificate>(read));
}

class KernelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { decided_ = new Decided(decide(two_sensing_agents)); }
  static void TearDownTestSuite() { delete decided_; }
  static json certificate(std::size_t claim) {
    const auto& r = decided_->claim(claim);
    EXPECT_TRUE(r.certificate != nullptr);
    return codec::to_json(*r.certificate);
  }
  static Decided* decided_;
};
Decided* KernelTest::decided_ = nullptr;

TEST_F(KernelTest, AcceptsWhatTheProverEmits) {
  for (std::size_t i = 0; i < decided_->program.claims.size(); ++i) {
    const auto& r = decided_->claim(i);
    EXPECT_TRUE(r.as_written) << r.claim.text;
    EXPECT_TRUE(r.kernel.accepted()) << r.claim.text << ": " << r.kernel.detail;
    EXPECT_EQ(check_json(certificate(i)).rejection, Rejection::none) << r.claim.text;
  }
}

TEST_F(KernelTest, TheRefutationNeedsASplitBecauseTheRootBoundIsZero) {
  // At the root each group may take the one free `p`, so counting alone gives 0: the tree must split.
  const json cert = certificate(0);
  const json& tree = cert["directions"][0]["infeasible"]["tree"];
  EXPECT_TRUE(tree.contains("children"));
}

TEST_F(KernelTest, DemandLeftUnserved) {
  // Agent a on cover {s}: B has no `s` and R adds only `q`, so a's demand has no instance.
  json cert = certificate(1);
  cert["directions"][0]["installation"] = json::array({json::array({1, 0, 0}), json::array({0, 1, 0})});
  EXPECT_EQ(check_json(cert).rejection, Rejection::demand_unserved);
}

TEST_F(KernelTest, InstanceUsedTwice) {
  // Both agents on {p}: B's one `p` would sit on two agents at once.
  json cert = certificate(1);
  cert["directions"][0]["installation"] = json::array({json::array({0, 1, 0}), json::array({0, 1, 0})});
  EXPECT_EQ(check_json(cert).rejection, Rejection::demand_unserved);
  // Both on {q}: R adds a single `q`.
  cert["directions"][0]["installation"] = json::array({json::array({0, 0, 1}), json::array({0, 0, 1})});
  EXPECT_EQ(check_json(cert).rejection, Rejection::demand_unserved);
}

TEST_F(KernelTest, WrongCount) {
  // Two agents placed where group a has one.
  json cert = certificate(1);
  cert["directions"][0]["installation"] = json::array({json::array({0, 1, 1}), json::array({0, 0, 1})});
  EXPECT_EQ(check_json(cert).rejection, Rejection::installation_invalid);
  // A group missing a cover's count.
  cert["directions"][0]["installation"] = json::array({json::array({0, 1}), json::array({0, 0, 1})});
  EXPECT_EQ(check_json(cert).rejection, Rejection::installation_invalid);
  // A stated group count that is not the recomputed one.
  cert = certificate(1);
  cert["directions"][0]["groups"][0]["count"] = 3;
  EXPECT_EQ(check_json(cert).rejection, Rejection::demand_mismatch);
}

// The first leaf of a tree, depth first.
json* first_leaf(json& node) {
  if (node.contains("bound")) return &node;
  return first_leaf(node["children"][0]["node"]);
}

TEST_F(KernelTest, FalseCountingBound) {
  json cert = certificate(0);
  json* leaf = first_leaf(cert["directions"][0]["infeasible"]["tree"]);
  (*leaf)["bound"] = (*leaf)["bound"].get<std::uint64_t>() + 1;
  EXPECT_EQ(check_json(cert).rejection, Rejection::bound_false);
}

TEST_F(KernelTest, ATrueBoundThatIsTooLow) {
  // The root alone with its true counting bound, 0 (see above), proves nothing about >= 1.
  json cert = certificate(0);
  cert["directions"][0]["infeasible"]["tree"] = json{{"bound", 0}};
  EXPECT_EQ(check_json(cert).rejection, Rejection::bound_too_low);
}

TEST_F(KernelTest, TreeMissingACase) {
  json cert = certificate(0);
  json& children = cert["directions"][0]["infeasible"]["tree"]["children"];
  ASSERT_GE(children.size(), 2u);
  json dropped = cert;
  dropped["directions"][0]["infeasible"]["tree"]["children"].erase(children.size() - 1);
  EXPECT_EQ(check_json(dropped).rejection, Rejection::tree_incomplete);
  json first_dropped = cert;
  first_dropped["directions"][0]["infeasible"]["tree"]["children"].erase(0);
  EXPECT_EQ(check_json(first_dropped).rejection, Rejection::tree_incomplete);
  // Shifting the first interval up by one leaves its low end uncovered.
  json shifted = cert;
  json& first = shifted["directions"][0]["infeasible"]["tree"]["children"][0];
  first["lo"] = first["lo"].get<std::uint64_t>() + 1;
  if (first["hi"] < first["lo"]) first["hi"] = first["lo"];
  EXPECT_EQ(check_json(shifted).rejection, Rejection::tree_incomplete);
  // A split on a cover that is no choice (the last cover of a group takes the rest).
  json last_cover = cert;
  last_cover["directions"][0]["infeasible"]["tree"]["cover"] = 2;
  EXPECT_EQ(check_json(last_cover).rejection, Rejection::tree_incomplete);
}

TEST_F(KernelTest, ProgramEditedSoItsDemandChanges) {
  json cert = certificate(0);
  // Agent a of `two` now runs `skip`: it demands nothing, so the groups stated by the prover are wrong.
  for (json& p : cert["protocols"]) {
    if (p["name"] == "two") p["agents"][0]["program"] = json{{"op", "skip"}};
  }
  EXPECT_EQ(check_json(cert).rejection, Rejection::demand_mismatch);
  // The primitive skill's uses edited: the demand becomes {p}.
  json skill_edited = certificate(1);
  for (json& s : skill_edited["skills"]) {
    if (s["name"] == "sense") s["uses"] = json{{"p", 1}};
  }
  EXPECT_EQ(check_json(skill_edited).rejection, Rejection::demand_mismatch);
}

TEST_F(KernelTest, ChannelMatchingThatDoesNotFit) {
  // A's 3-bit link is carried by B's 4-bit one: 0 bits unmatched. Claiming 3 unmatched does not add up.
  json cert = certificate(1);
  cert["directions"][0]["channels"]["unmatched_bits"] = 3;
  EXPECT_EQ(check_json(cert).rejection, Rejection::channel_invalid);
  // Matching a channel twice.
  cert = certificate(1);
  cert["directions"][0]["channels"]["matching"] = json::array({json{{"a", 0}, {"b", 0}, {"count", 2}}});
  EXPECT_EQ(check_json(cert).rejection, Rejection::channel_invalid);
}

TEST_F(KernelTest, VerdictFlippedOrEvidenceRemoved) {
  json flipped = certificate(1);
  flipped["verdict"] = "refuted";
  EXPECT_EQ(check_json(flipped).rejection, Rejection::verdict_wrong);
  json bare = certificate(0);
  bare["directions"][0].erase("infeasible");
  EXPECT_EQ(check_json(bare).rejection, Rejection::evidence_missing);
  json minimal = certificate(2);
  ASSERT_TRUE(minimal["directions"][0].contains("no_cheaper"));
  minimal["directions"][0].erase("no_cheaper");
  EXPECT_EQ(check_json(minimal).rejection, Rejection::evidence_missing);
  // A no-cheaper tree proving a lower threshold than R's cost (1) bounds another quantity.
  json lower = certificate(2);
  lower["directions"][0]["no_cheaper"]["threshold"] = 0;
  EXPECT_EQ(check_json(lower).rejection, Rejection::evidence_missing);
}

TEST_F(KernelTest, AnExclusiveDemandCountedByTheRootBound) {
  // `rolling` needs two wheels at once; B (`one`) has one, so counting at the root already gives 1:
  // a one-leaf tree.
  const json cert = certificate(3);
  const json& tree = cert["directions"][0]["infeasible"]["tree"];
  EXPECT_EQ(tree, (json{{"bound", 1}}));
}

// `two <= one + q minimal` needs a tree for "no addition cheaper than q's cost 1 serves". Two agents need
// an `s` (or a `p` or `q`, each providing it) and B has one `p`, so every completion buys one: the LP
// relaxation's value is 1, and its dual prices make the root a leaf with bound 1. Counting alone gives 0
// there (each group sees the free `p`; see above), so the leaf must carry its prices.
json& no_cheaper_tree(json& cert) { return cert["directions"][0]["no_cheaper"]["tree"]; }

TEST_F(KernelTest, TheNoCheaperTreeIsOneLeafWithPrices) {
  json cert = certificate(2);
  const json& tree = no_cheaper_tree(cert);
  ASSERT_TRUE(tree.contains("bound")) << tree.dump();
  EXPECT_EQ(tree["bound"].get<std::uint64_t>(), 1u);
  ASSERT_TRUE(tree.contains("prices"));
  EXPECT_FALSE(tree["prices"].empty());
}

TEST_F(KernelTest, PricesRemovedLeaveCountingAloneShort) {
  json cert = certificate(2);
  no_cheaper_tree(cert).erase("prices");
  EXPECT_EQ(check_json(cert).rejection, Rejection::bound_false);
}

TEST_F(KernelTest, APriceAboveItsCostIsRefused) {
  // A price above a type's cost would overstate the bound (weak duality needs 0 <= price <= cost);
  // 2^20 is a price of exactly 1, the cost of every resource here.
  json cert = certificate(2);
  json& prices = no_cheaper_tree(cert)["prices"];
  prices[prices.begin().key()] = (std::uint64_t{1} << 20) + 1;
  const KernelResult r = check_json(cert);
  EXPECT_EQ(r.rejection, Rejection::bound_false);
  EXPECT_NE(r.detail.find("price"), std::string::npos) << r.detail;
}

TEST_F(KernelTest, VersionOneCertificatesAreStillRead) {
  // The refutation's tree uses counting alone, so it reads the same in version 1 (no prices).
  json cert = certificate(0);
  cert["version"] = 1;
  EXPECT_EQ(check_json(cert).rejection, Rejection::none);
  cert["version"] = 3;
  EXPECT_EQ(check_json(cert).rejection, Rejection::malformed);
}

TEST_F(KernelTest, MalformedJsonIsNamedNotThrown) {
  EXPECT_EQ(check_json(json::object()).rejection, Rejection::malformed);
  json cert = certificate(1);
  cert["version"] = 99;
  EXPECT_EQ(check_json(cert).rejection, Rejection::malformed);
  cert = certificate(1);
  cert["protocols"][0]["agents"][0]["count"] = -1;
  EXPECT_EQ(check_json(cert).rejection, Rejection::malformed);
}

TEST(KernelSkills, CyclicSkillRejected) {
  Certificate c;
  calc::Skill a;
  a.name = "a";
  a.composite = true;
  a.body.op = calc::Program::Op::skill;
  a.body.skill = 0;  // a = a
  c.skills.add(a);
  c.resources.close();
  EXPECT_EQ(check_certificate(c).rejection, Rejection::cyclic_skill);
}

}  // namespace
}  // namespace iinv::kernel
