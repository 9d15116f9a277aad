// The reorientation protocols run from spec files: behaviours bound by skill name, runs checked against
// the static signature, and equivalence by simulation (two seeds alike, a 60-degree goal different).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calculus/signature.hpp"
#include "sim/campaign/campaign.hpp"
#include "sim/experiments/signature_check.hpp"

namespace iinv::sim {
namespace {

const std::string reorientation_spec = std::string(IINV_SOURCE_DIR) + "/specs/sim/reorientation-sim.iinv";

std::unique_ptr<LoadedSpec> spec_from_text(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "iinv-sim-test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return load_spec(path.string());
}

// A small world for the failure cases: one robot that does not carry what its behaviours read.
const char* lying_robots = R"(
resource translate-motor : effector;
resource rotate-motor : effector;
resource contact : sensor;
resource orientation : sensor;
resource bumper-8 : sensor provides contact, orientation;
resource force-sensor : sensor;
resource radio : communication;
robot R has translate-motor, rotate-motor, bumper-8, radio;
skill prim-push uses translate-motor;
skill align uses rotate-motor, orientation;
skill push-track = prim-push ; align;
skill blocked? uses contact;   # the behaviour reads the force sensor: the spec understates it
skill pass-token(to) uses radio;
skill levitate uses translate-motor;
protocol liar { agent r1 : R runs push-track until blocked?; }
protocol chatty { agent r1, r2 : R runs push-track until blocked? ; pass-token(r2); }
protocol magic { agent r1 : R runs levitate; }
scenario short { trials 1; time-limit 3 s; time-step 4 ms; }
)";

TEST(Reorientation, SkillWithoutBehaviourIsAnErrorNamingIt) {
  auto spec = spec_from_text("magic.iinv", lying_robots);
  ASSERT_TRUE(spec->ok);
  diag::Diagnostics diags;
  auto settings = scenario_settings(*spec, "short");
  ASSERT_TRUE(settings);
  EXPECT_FALSE(run_campaign(*spec, "magic", *settings, {}, diags, {}));
  ASSERT_TRUE(diags.has_errors());
  EXPECT_EQ(diags.items().back().code, "E0912");
  EXPECT_NE(diags.items().back().message.find("'levitate'"), std::string::npos);
}

// blocked? reads the drive's force sensor, which robot R lacks: the run fails naming it.
TEST(Reorientation, UndeclaredResourceFailsTheRun) {
  auto spec = spec_from_text("liar.iinv", lying_robots);
  ASSERT_TRUE(spec->ok);
  diag::Diagnostics diags;
  auto settings = scenario_settings(*spec, "short");
  ASSERT_TRUE(settings);
  auto campaign = run_campaign(*spec, "liar", *settings, {}, diags, {});
  ASSERT_TRUE(campaign);
  ASSERT_FALSE(campaign->violations.empty());
  EXPECT_NE(campaign->violations[0].find("force-sensor"), std::string::npos) << campaign->violations[0];
}

// pass-token(r2) without a declared link: the message is counted and reported as undeclared.
TEST(Reorientation, UndeclaredMessagesFailTheRun) {
  auto spec = spec_from_text("chatty.iinv", lying_robots);
  ASSERT_TRUE(spec->ok);
  diag::Diagnostics diags;
  auto settings = scenario_settings(*spec, "short");
  ASSERT_TRUE(settings);
  auto campaign = run_campaign(*spec, "chatty", *settings, {}, diags, {});
  ASSERT_TRUE(campaign);
  bool message_violation = false;
  for (const auto& v : campaign->violations)
    message_violation = message_violation || v.find("on no declared channel") != std::string::npos;
  EXPECT_TRUE(message_violation);
}

// Trials 0-3 of the couch scenario (seed 1) on two threads.
std::optional<Campaign> four_couch_trials(const LoadedSpec& spec, const std::string& protocol) {
  diag::Diagnostics diags;
  auto settings = scenario_settings(spec, "couch");
  if (!settings) return std::nullopt;
  settings->trials = 4;
  CampaignOptions options;
  options.threads = 2;
  return run_campaign(spec, protocol, *settings, options, diags, {});
}

// local-offline from reorientation.iinv conforms to its signature, and the experimenter stops it within
// goal-tolerance (3 deg) of the 90-degree goal, so every final rotation lies in 90 +- 3 deg plus what the
// object slides after the stop (allow 2 deg more).
TEST(Reorientation, LocalOfflineConformsAndReachesTheGoal) {
  auto spec = load_spec(reorientation_spec);
  ASSERT_TRUE(spec->ok);
  auto campaign = four_couch_trials(*spec, "local-offline");
  ASSERT_TRUE(campaign);
  EXPECT_TRUE(campaign->violations.empty()) << campaign->violations.front();
  EXPECT_EQ(campaign->reached_goal, 4U);
  for (const auto& o : campaign->outcomes) {
    EXPECT_NEAR(degrees(o.final_displacement.theta), 90.0, 5.0);
    EXPECT_GT(o.messages.size(), 0U);  // the token ring carried messages
  }
}

// Each of the four protocols of specs/reorientation.iinv, run as written, turns the couch to its goal.
// Expected counts: the measured run of 2026-12-13 (docs/simulator.md, "Measured"), trials 0-3 of seed 1:
// local-offline 4/4, global-offline 3/4 (trial 0 stops at 81 deg), synch-online 4/4, asynch-online 4/4.
// The test asks for at least 3 of 4 each, so one behaviour change that costs a trial still passes, two fail.
TEST(Reorientation, EveryProtocolReachesTheGoal) {
  auto spec = load_spec(reorientation_spec);
  ASSERT_TRUE(spec->ok);
  for (const char* protocol : {"local-offline", "global-offline", "synch-online", "asynch-online"}) {
    auto campaign = four_couch_trials(*spec, protocol);
    ASSERT_TRUE(campaign) << protocol;
    EXPECT_TRUE(campaign->violations.empty()) << protocol << ": " << campaign->violations.front();
    EXPECT_GE(campaign->reached_goal, 3U) << protocol;
  }
}

// Deterministic for any thread count: trial i depends on (seed, i) only.
TEST(Reorientation, SameResultsForOneAndTwoThreads) {
  auto spec = load_spec(reorientation_spec);
  ASSERT_TRUE(spec->ok);
  diag::Diagnostics diags;
  auto settings = scenario_settings(*spec, "couch");
  ASSERT_TRUE(settings);
  settings->trials = 2;
  settings->time_limit = 4.0;
  CampaignOptions one, two;
  two.threads = 2;
  auto a = run_campaign(*spec, "synch-online", *settings, one, diags, {});
  auto b = run_campaign(*spec, "synch-online", *settings, two, diags, {});
  ASSERT_TRUE(a && b);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a->outcomes[i].final_displacement.x, b->outcomes[i].final_displacement.x);
    EXPECT_EQ(a->outcomes[i].final_displacement.theta, b->outcomes[i].final_displacement.theta);
  }
}

// A world without agents that replays a trial's motor commands step by step moves exactly as the trial did
// (the physics is deterministic and reads nothing else the behaviours do), so bench/sim can time the physics
// of the scene's motion without its behaviours. The object must also have moved at all, or the comparison
// would hold for a world at rest.
TEST(Reorientation, ReplayedWheelCommandsMoveTheSceneAlike) {
  const BehaviourRegistry registry = standard_behaviours();
  auto spec = load_spec(reorientation_spec);
  ASSERT_TRUE(spec->ok);
  const auto settings = scenario_settings(*spec, "couch");
  diag::Diagnostics diags;
  const auto binding = bind_protocol(*spec->model.protocol("synch-online"), spec->model.skills, spec->model.resources,
                                     registry, diags, {});
  ASSERT_TRUE(settings && binding);
  ReorientationTrial original(*binding, *settings, 0, registry, true, 0.5);
  ReorientationTrial replay(*binding, *settings, 0, registry, false, 0.5);
  for (int i = 0; i < 1500; ++i) {  // 6 s at 4 ms
    original.step();
    replay.step_replaying(original.wheel_commands());
  }
  const auto a = original.outcome().trajectory, b = replay.outcome().trajectory;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].object.x, b[i].object.x) << "sample " << i;
    EXPECT_EQ(a[i].object.theta, b[i].object.theta) << "sample " << i;
    ASSERT_EQ(a[i].robots.size(), b[i].robots.size());
    for (std::size_t r = 0; r < a[i].robots.size(); ++r) EXPECT_EQ(a[i].robots[r].y, b[i].robots[r].y);
  }
  EXPECT_GT(std::abs(a.back().object.theta - a.front().object.theta), radians(5.0));
}

// Two seeds of local-offline both end in 90 +- 5 deg (above), so their robust Hausdorff distance is at
// most 10 deg... in practice the stop rule bounds it by the tolerance band (6 deg) < epsilon 10 deg:
// equivalent. With a 60-degree goal the two limit sets are 30 deg apart (> epsilon): different.
// Six trials are below the default design's minimum of 36 (inconclusive, asking for 36); the test's design
// accepts a 0.5 difference in success rates and is powered at rate 1, whose minimum is 4 (z^2 (1 - m) / m
// = 3.84 < n, tests/sim/success_rates_test.cpp), so six trials decide.
TEST(Reorientation, TwoSeedsEquivalentAndSixtyDegreesDifferent) {
  auto spec = load_spec(reorientation_spec);
  ASSERT_TRUE(spec->ok);
  diag::Diagnostics diags;
  auto settings = scenario_settings(*spec, "couch-60");
  ASSERT_TRUE(settings);
  settings->trials = 6;
  CampaignOptions left, right;
  left.threads = right.threads = 2;
  right.seed_offset = 1;
  auto a = run_campaign(*spec, "local-offline", *settings, left, diags, {});
  auto b = run_campaign(*spec, "local-offline", *settings, right, diags, {});
  auto c = run_campaign(*spec, "local-offline-60", *settings, right, diags, {});
  ASSERT_TRUE(a && b && c);
  const EquivalenceResult too_few = compare_campaigns(*a, *b, *settings);
  EXPECT_EQ(too_few.verdict, Verdict::inconclusive);
  EXPECT_EQ(too_few.trials_needed, 36u);
  settings->success_margin = 0.5;
  settings->design_success = 1.0;
  EXPECT_EQ(compare_campaigns(*a, *b, *settings).verdict, Verdict::equivalent);
  const EquivalenceResult different = compare_campaigns(*a, *c, *settings);
  EXPECT_EQ(different.verdict, Verdict::different);
  EXPECT_NEAR(degrees(different.statistic), 30.0, 6.0);
}

}  // namespace
}  // namespace iinv::sim
