// Scenario keys read from spec text by elaboration: units converted, unknown keys and bad values located errors,
// and the typed settings applied on top of the defaults.
#include <gtest/gtest.h>

#include "elab/elaborate.hpp"
#include "elab/loader.hpp"
#include "scenario/scenario.hpp"

namespace iinv::sim {
namespace {

struct Parsed {
  diag::SourceManager sources;
  diag::Diagnostics diags;
  elab::Model model;
  ScenarioSettings settings;
  bool ok = false;
};

std::unique_ptr<Parsed> parse(const std::string& body) {
  auto p = std::make_unique<Parsed>();
  const auto loaded = elab::load_text("test.iinv", "scenario s { " + body + " }\n", ".", p->sources, p->diags);
  p->model = elab::elaborate(loaded, p->diags);
  p->ok = !p->diags.has_errors();
  const elab::Scenario* scenario = p->model.scenario("s");
  EXPECT_NE(scenario, nullptr) << "a scenario with bad entries is still declared";
  if (scenario) scenario->settings.apply_to(p->settings);
  return p;
}

// Unit conversion is docs/language.md §2's: cm -> m, g -> kg, deg -> rad, ms -> s.
TEST(Scenario, ValuesAreConvertedToSi) {
  auto p = parse(
      "object-length 120 cm; object-mass 2500 g; goal 60 deg; time-step 4 ms; floor-friction 0.2 .. 0.3; "
      "trials 12; compare pose; epsilon 5 cm;");
  ASSERT_TRUE(p->ok);
  EXPECT_DOUBLE_EQ(p->settings.object_length, 1.2);
  EXPECT_DOUBLE_EQ(p->settings.object_mass, 2.5);
  EXPECT_NEAR(p->settings.goal, std::numbers::pi / 3, 1e-12);
  EXPECT_DOUBLE_EQ(p->settings.time_step, 0.004);
  EXPECT_DOUBLE_EQ(p->settings.floor_friction.low, 0.2);
  EXPECT_DOUBLE_EQ(p->settings.floor_friction.high, 0.3);
  EXPECT_EQ(p->settings.trials, 12U);
  EXPECT_EQ(p->settings.compare, CompareCoordinates::pose);
  EXPECT_DOUBLE_EQ(p->settings.epsilon, 0.05);
}

TEST(Scenario, UnknownKeyIsALocatedErrorWithASuggestion) {
  auto p = parse("trails 5;");
  EXPECT_FALSE(p->ok);
  ASSERT_EQ(p->diags.error_count(), 1U);
  const diag::Diagnostic& d = p->diags.items().back();
  EXPECT_EQ(d.code, "E0901");
  ASSERT_TRUE(d.help.has_value());
  EXPECT_NE(d.help->find("trials"), std::string::npos);
  // "scenario s { " is 13 characters: the key starts at column 14 of line 1.
  EXPECT_EQ(diag::location(p->sources, d.span), "test.iinv:1:14");
}

TEST(Scenario, OutOfRangeAndWrongUnitAreErrors) {
  auto p = parse("object-mass 50 kg; time-step 4 m; goal 1.5; trials 2.5; compare angle;");
  EXPECT_FALSE(p->ok);
  std::vector<std::string> codes;
  for (const auto& d : p->diags.items()) codes.push_back(d.code);
  // 50 kg > 10 kg; metres are not a time; an angle needs its unit; trials is a whole number; compare is theta|pose.
  EXPECT_EQ(codes, (std::vector<std::string>{"E0904", "E0903", "E0903", "E0904", "E0902"}));
}

TEST(Scenario, EpsilonTakesTheUnitOfTheComparedCoordinates) {
  auto p = parse("compare theta; epsilon 5 cm;");
  EXPECT_FALSE(p->ok);
  EXPECT_EQ(p->diags.items().back().code, "E0903");
}

// The wheel keys (docs/simulator.md, "Wheel traction"): 4000 g -> 4 kg, 5 cm -> 0.05 m, 3 cm -> 0.03 m; a
// misspelt traction model names the nearest one; 200 kg is above robot-mass's 100 kg.
TEST(Scenario, WheelKeys) {
  auto p = parse(
      "traction coulomb; wheel-friction 0.7; robot-mass 4000 g; drive-force 30 N; drive-free-speed 0.6; "
      "slip-limit 5 cm; cornering-stiffness 5; tyre-relaxation-length 3 cm;");
  ASSERT_TRUE(p->ok);
  EXPECT_EQ(p->settings.traction, WheelTraction::coulomb);
  EXPECT_DOUBLE_EQ(p->settings.wheel_friction, 0.7);
  EXPECT_DOUBLE_EQ(p->settings.robot_mass, 4.0);
  EXPECT_DOUBLE_EQ(p->settings.drive_force, 30.0);
  EXPECT_DOUBLE_EQ(p->settings.drive_free_speed, 0.6);
  EXPECT_DOUBLE_EQ(p->settings.slip_limit, 0.05);
  EXPECT_DOUBLE_EQ(p->settings.cornering_stiffness, 5.0);
  EXPECT_DOUBLE_EQ(p->settings.relaxation_length, 0.03);
  auto bad = parse("traction colomb; robot-mass 200 kg;");
  EXPECT_FALSE(bad->ok);
  ASSERT_EQ(bad->diags.error_count(), 2U);
  EXPECT_EQ(bad->diags.items()[0].code, "E0902");
  ASSERT_TRUE(bad->diags.items()[0].help.has_value());
  EXPECT_NE(bad->diags.items()[0].help->find("coulomb"), std::string::npos);
  EXPECT_EQ(bad->diags.items()[1].code, "E0904");
}

}  // namespace
}  // namespace iinv::sim
