// Channels bought from a catalogue (docs/design.md, "Channels"): the staircase of least channel costs, the
// declarations, and fronts whose points buy channels, with kernel-checked certificates. Every number is by
// hand, as each test says.
#include <gtest/gtest.h>

#include "design/front.hpp"
#include "design/team_channels.hpp"
#include "driver/check.hpp"
#include "kernel/kernel.hpp"

namespace iinv {
namespace {

calc::Channel channel(calc::Channel::Kind kind, std::uint64_t bits, std::uint64_t multiplicity) {
  calc::Channel c;
  c.kind = kind;
  c.bits = bits;
  c.multiplicity = multiplicity;
  return c;
}

constexpr auto link = calc::Channel::Kind::link;
constexpr auto broadcast = calc::Channel::Kind::broadcast;

TEST(DesignChannels, TheStaircaseIsTheLeastCostOfEachK) {
  // The task: three 1-bit links, one 2-bit link, one 8-bit broadcast (13 bits). Offers: 1-bit links at 1,
  // 4-bit links at 2, 16-bit broadcasts at 5. So a 1-bit link is carried for 1, the 2-bit one for 2 (only
  // the 4-bit offer carries it), the broadcast for 5. By hand, the most bits carried for each cost:
  // 0:0 1:1 2:2 3:1+1+1 4:1+1+2 5:8 6:8+1 7:8+2 8:8+1+2 9:8+1+1+2 10:8+1+1+1+2, so k* = 13 - carried.
  const auto plans = design::channel_plans(
      {channel(link, 1, 3), channel(link, 2, 1), channel(broadcast, 8, 1)},
      {{link, 1, 1, {}, std::nullopt}, {link, 4, 2, {}, std::nullopt}, {broadcast, 16, 5, {}, std::nullopt}});
  ASSERT_EQ(plans.error, "");
  std::vector<std::pair<std::uint64_t, std::uint64_t>> steps;
  for (const design::ChannelPlan& p : plans.plans) steps.emplace_back(p.cost, p.bits);
  EXPECT_EQ(steps, (std::vector<std::pair<std::uint64_t, std::uint64_t>>{
                       {0, 13}, {1, 12}, {2, 11}, {3, 10}, {4, 9}, {5, 5}, {6, 4}, {7, 3}, {8, 2}, {9, 1}, {10, 0}}));
  // The last buys everything: three 1-bit links, one 4-bit link and one 16-bit broadcast.
  EXPECT_EQ(design::channels_text(plans.plans.back().bought),
            "3 links of 1 bit, 1 link of 4 bits, 1 broadcast of 16 bits");
  EXPECT_EQ(design::cheapest_plan_within(plans.plans, 6), std::optional<std::size_t>(5));  // (5, 5)
  EXPECT_EQ(design::cheapest_plan_within(plans.plans, 13), std::optional<std::size_t>(0));
}

TEST(DesignChannels, ALimitSendsTheRestToADearerOffer) {
  // The task: two 1-bit links and one 3-bit link (5 bits). Offers: one 1-bit link at 1 (limit 1), 4-bit
  // links at 3. By hand, over every purchase (a 1-bit links, b 4-bit links; the 3-bit link needs a 4-bit
  // one, the 1-bit links take the 1-bit one first): (a, b) = (0, 0) costs 0 and carries 0; (1, 0) 1 and 1;
  // (0, 1) 3 and 3; (1, 1) 4 and 4; (0, 2) 6 and 4 (beaten); (1, 2) 7 and 5; (0, 3) 9 and 5 (beaten).
  // So k* = 5 - carried: (0, 5), (1, 4), (3, 2), (4, 1), (7, 0).
  elab::CatalogueChannel one{link, 1, 1, {}, 1};
  const auto plans =
      design::channel_plans({channel(link, 1, 2), channel(link, 3, 1)}, {one, {link, 4, 3, {}, std::nullopt}});
  ASSERT_EQ(plans.error, "");
  std::vector<std::pair<std::uint64_t, std::uint64_t>> steps;
  for (const design::ChannelPlan& p : plans.plans) steps.emplace_back(p.cost, p.bits);
  EXPECT_EQ(steps, (std::vector<std::pair<std::uint64_t, std::uint64_t>>{{0, 5}, {1, 4}, {3, 2}, {4, 1}, {7, 0}}));
  EXPECT_EQ(design::channels_text(plans.plans.back().bought), "1 link of 1 bit, 2 links of 4 bits");
  // Without the limit (the knapsack): the 1-bit links at 1 each, the 3-bit one on a 4-bit link at 3; the
  // most carried for each cost is 0:0 1:1 2:1+1 3:3 4:3+1 5:3+1+1, so k* = 5 - carried.
  const auto free = design::channel_plans({channel(link, 1, 2), channel(link, 3, 1)},
                                          {{link, 1, 1, {}, std::nullopt}, {link, 4, 3, {}, std::nullopt}});
  steps.clear();
  for (const design::ChannelPlan& p : free.plans) steps.emplace_back(p.cost, p.bits);
  EXPECT_EQ(steps,
            (std::vector<std::pair<std::uint64_t, std::uint64_t>>{{0, 5}, {1, 4}, {2, 3}, {3, 2}, {4, 1}, {5, 0}}));
}

TEST(DesignChannels, AChannelNoOfferCarriesStaysUnmatched) {
  // A 2-bit broadcast and only links for sale: nothing to buy, k* stays 2.
  const auto plans = design::channel_plans({channel(broadcast, 2, 1)}, {{link, 8, 1, {}, std::nullopt}});
  ASSERT_EQ(plans.plans.size(), 1u);
  EXPECT_EQ(plans.plans[0].bits, 2u);
  EXPECT_EQ(design::cheapest_plan_within(plans.plans, 1), std::nullopt);
}

// The ring of docs/language.md §11: two agents needing a motor and a radio each, two 1-bit links.
const char* const ring =
    "resource motor : effector;\nresource radio : communication;\nskill push uses motor;\n"
    "skill wait-token uses radio;\nrobot bot has motor, radio;\n"
    "protocol ring {\n  agent a, b : bot runs repeat (wait-token ; push);\n  link a -> b, b -> a : token bits 1;\n}\n";

bool has_code(const driver::CheckedProgram& p, const std::string& code) {
  for (const diag::Diagnostic& d : p.diags.items()) {
    if (d.code == code) return true;
  }
  return false;
}

TEST(DesignChannels, CatalogueChannelsAreKeptAndMisusesReported) {
  const auto p = driver::load_text(
      "ring.iinv",
      std::string(ring) + "catalogue shop { robot bot cost 3; link bits 1 cost 2; broadcast bits 8 cost 5; }\n");
  ASSERT_FALSE(p.input_errors());
  const elab::Catalogue& c = p.model.catalogues.at("shop");
  ASSERT_EQ(c.channels.size(), 2u);
  EXPECT_EQ(c.channels[0].kind, link);
  EXPECT_EQ(c.channels[0].bits, 1u);
  EXPECT_EQ(c.channels[0].cost, 2u);
  EXPECT_EQ(c.channels[1].kind, broadcast);
  auto load = [](const std::string& entries) {
    return driver::load_text("ring.iinv", std::string(ring) + "catalogue shop { robot bot cost 3; " + entries + " }\n");
  };
  EXPECT_TRUE(has_code(load("link cost 2;"), "E0811"));
  EXPECT_TRUE(has_code(load("link bits 1;"), "E0804"));
  EXPECT_TRUE(has_code(load("link bits 1 bits 2 cost 1;"), "E0803"));
  EXPECT_TRUE(has_code(load("link bits 1 cost 1; link bits 1 cost 2;"), "E0805"));
  EXPECT_FALSE(has_code(load("link bits 1 cost 1; broadcast bits 1 cost 2;"), "E0805"));
  EXPECT_TRUE(has_code(load("link bits 1 cost 1 limit 0;"), "E0806"));
  EXPECT_TRUE(has_code(load("link bits 1 cost 1 limit 1 limit 2;"), "E0803"));
  const auto limited = load("link bits 1 cost 1 limit 2;");
  ASSERT_FALSE(limited.input_errors());
  EXPECT_EQ(limited.model.catalogues.at("shop").channels[0].limit, std::optional<std::uint64_t>(2));
}

struct Ring {
  driver::CheckedProgram program;
  design::DesignResult result;
};

Ring design_ring(std::optional<std::uint64_t> max_bits) {
  Ring r{
      driver::load_text("ring.iinv", std::string(ring) + "catalogue shop { robot bot cost 3; link bits 1 cost 2; }\n"),
      {}};
  r.result =
      design::run_design(r.program.model, design::DesignQuery{"ring from shop", {"ring"}, "shop", {}, max_bits}, {});
  return r;
}

std::vector<elab::FrontPoint> points(const design::DesignResult& r) {
  std::vector<elab::FrontPoint> out;
  for (const design::FrontPoint& p : r.front) out.push_back({p.cost, p.bits, p.bodies});
  return out;
}

TEST(DesignChannels, AFrontTradesBoughtLinksAgainstBits) {
  // Two bots (6) leave both bits; each bought link (2) carries one: (6, 2, 2), (8, 1, 2), (10, 0, 2).
  const Ring r = design_ring(std::nullopt);
  ASSERT_FALSE(r.result.input_error) << r.result.error;
  EXPECT_TRUE(r.result.certificates_ok);
  EXPECT_FALSE(r.result.budget_exhausted);
  EXPECT_EQ(points(r.result), (std::vector<elab::FrontPoint>{{6, 2, 2}, {8, 1, 2}, {10, 0, 2}}));
  for (const design::FrontPoint& p : r.result.front) {
    EXPECT_TRUE(p.proved);
    ASSERT_TRUE(p.serving.certificate != nullptr);
    EXPECT_TRUE(p.serving.kernel.accepted());
    EXPECT_EQ(p.serving.certificate->claim.bits, std::optional<std::uint64_t>(p.bits));
    ASSERT_EQ(p.no_cheaper.size(), 1u);
    EXPECT_EQ(p.no_cheaper[0].channel_cost, 2 * (2 - p.bits));  // the least links within its bits
  }
  // max-bits 1 drops the point that buys nothing.
  EXPECT_EQ(points(design_ring(1).result), (std::vector<elab::FrontPoint>{{8, 1, 2}, {10, 0, 2}}));
}

TEST(DesignChannels, ALimitedLinkMakesTheLastBitDearer) {
  // One 1-bit link at 2 for sale (limit 1), 4-bit links at 3: two bots (6) leave the ring's 2 bits; the
  // cheap link carries one (8, 1, 2); the second bit needs a 4-bit link, 2 + 3 = 5 (11, 0, 2), against
  // (10, 0, 2) without the limit. One 4-bit link alone (9, 1, 2) is beaten by (8, 1, 2).
  const driver::CheckedProgram program = driver::load_text(
      "ring.iinv",
      std::string(ring) + "catalogue shop { robot bot cost 3; link bits 1 cost 2 limit 1; link bits 4 cost 3; }\n");
  ASSERT_FALSE(program.input_errors());
  const design::DesignResult r =
      design::run_design(program.model, design::DesignQuery{"ring from shop", {"ring"}, "shop", {}, {}}, {});
  ASSERT_FALSE(r.input_error) << r.error;
  EXPECT_TRUE(r.certificates_ok);
  EXPECT_EQ(points(r), (std::vector<elab::FrontPoint>{{6, 2, 2}, {8, 1, 2}, {11, 0, 2}}));
  for (const design::FrontPoint& p : r.front) {
    EXPECT_TRUE(p.proved);
    EXPECT_TRUE(p.serving.kernel.accepted());
  }
}

TEST(DesignChannels, EditedChannelEvidenceIsRejected) {
  const Ring r = design_ring(0);
  ASSERT_EQ(points(r.result), (std::vector<elab::FrontPoint>{{10, 0, 2}}));
  const kernel::Certificate& cert = *r.result.front[0].serving.certificate;
  ASSERT_TRUE(kernel::check_certificate(cert).accepted());
  {  // the bought links taken out of the team: the ring's 2 bits no longer fit in k = 0
    kernel::Certificate edited = cert;
    for (calc::Protocol& p : edited.protocols) {
      if (p.name != "ring") p.channels.clear();
    }
    edited.directions.front().channel_matching.clear();
    edited.directions.front().unmatched_bits = 2;
    EXPECT_FALSE(kernel::check_certificate(edited).accepted());
  }
  {  // the matching left as it is, the unmatched bits overstated
    kernel::Certificate edited = cert;
    edited.directions.front().unmatched_bits = 1;
    EXPECT_FALSE(kernel::check_certificate(edited).accepted());
  }
}

}  // namespace
}  // namespace iinv
