// `--report`'s pictures read back: every panel of every SVG holds the data it was given (the outcomes
// picture's first two panels were empty while the figure's panel vector reallocated under references).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "sim/campaign/campaign.hpp"
#include "sim/campaign/report.hpp"

namespace iinv::sim {
namespace {

// What PLplot's svg device draws: polylines (stroke colour, points) and text (fill colour, page x, text).
struct Drawn {
  bool is_text = false;
  std::string colour;
  double x = 0.0;          ///< the first point's (or the text's) page x, which tells the panel column
  std::size_t points = 0;  ///< a polyline's point count
  std::string text;        ///< a text's characters, entities decoded
};

std::string decode(const std::string& raw) {
  std::string text;
  for (std::size_t i = 0; i < raw.size();) {
    if (raw.compare(i, 3, "&#x") == 0) {
      const std::size_t end = raw.find(';', i);
      const long code = std::stol(raw.substr(i + 3, end - i - 3), nullptr, 16);
      text += code < 128 ? static_cast<char>(code) : '?';  // markers are U+25CB and the like
      i = end + 1;
    } else {
      text += raw[i++];
    }
  }
  return text;
}

std::vector<Drawn> read_svg(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string svg = buffer.str();
  std::vector<Drawn> drawn;
  const std::regex polyline(R"re(<polyline[^>]*stroke="(#[0-9A-F]{6})"[^>]*points="([^"]*)")re");
  const std::regex text(
      R"re(<text[^>]*fill="(#[0-9A-F]{6})"[^>]*matrix\([^ ]+ [^ ]+ [^ ]+ [^ ]+ ([-0-9.]+) [^>]*>\s*<tspan[^>]*>([^<]*)</tspan>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), polyline); it != std::sregex_iterator(); ++it) {
    Drawn d;
    d.colour = (*it)[1];
    const std::string points = (*it)[2];
    d.x = std::stod(points);
    for (char c : points) d.points += c == ',' ? 1 : 0;
    drawn.push_back(d);
  }
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    Drawn d;
    d.is_text = true;
    d.colour = (*it)[1];
    d.x = std::stod((*it)[2]);
    d.text = decode((*it)[3]);
    drawn.push_back(d);
  }
  return drawn;
}

const char* const blue = "#1F77B4";    // plot::Colour::blue: the first campaign, robot 1
const char* const orange = "#FF7F0E";  // plot::Colour::orange: the second campaign, robot 2

std::size_t count(const std::vector<Drawn>& drawn, const std::function<bool(const Drawn&)>& test) {
  return static_cast<std::size_t>(std::count_if(drawn.begin(), drawn.end(), test));
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("iinv-report-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

// Two protocols, 3 short trials each (3 s simulated, trajectories of trial 0 every 0.25 s).
TEST_F(Report, EveryPanelHoldsItsData) {
  auto spec = load_spec(std::string(IINV_SOURCE_DIR) + "/specs/sim/reorientation-sim.iinv");
  ASSERT_TRUE(spec->ok);
  diag::Diagnostics diags;
  auto settings = scenario_settings(*spec, "couch");
  ASSERT_TRUE(settings);
  settings->trials = 3;
  settings->time_limit = 3.0;
  CampaignOptions options;
  options.record_interval = 0.25;
  options.recorded_trials = 1;
  auto a = run_campaign(*spec, "asynch-online", *settings, options, diags, {});
  options.seed_offset = 1;
  auto b = run_campaign(*spec, "local-offline", *settings, options, diags, {});
  ASSERT_TRUE(a && b);
  write_report(dir_.string(), *settings, {*a, *b}, {compare_campaigns(*a, *b, *settings)});

  // The outcomes picture: three columns of 500 px (1500 px wide).
  const auto outcomes = read_svg(dir_ / "outcomes.svg");
  auto in_column = [](const Drawn& d, int column) { return d.x >= 500.0 * column && d.x < 500.0 * (column + 1); };
  for (const auto& [campaign, colour] : {std::pair{&*a, blue}, std::pair{&*b, orange}}) {
    SCOPED_TRACE(campaign->protocol);
    // Final configurations: one circle marker per trial, and the legend's sample, which draws the series'
    // own marker (src/plot draws legend samples with the series' glyph).
    EXPECT_EQ(
        count(outcomes,
              [&](const Drawn& d) { return d.is_text && d.colour == colour && in_column(d, 0) && d.text == "?"; }),
        campaign->outcomes.size() + 1);
    // Final rotation: one histogram outline (more than the legend's two-point sample line).
    EXPECT_EQ(
        count(outcomes,
              [&](const Drawn& d) { return !d.is_text && d.colour == colour && in_column(d, 1) && d.points > 2; }),
        1u);
    // Rotation over time: trial 0's curve, one point per recorded sample.
    const std::size_t samples = campaign->outcomes[0].rotation_curve.size();
    ASSERT_GE(samples, 12u);  // 3 s every 0.25 s
    EXPECT_EQ(count(outcomes,
                    [&](const Drawn& d) {
                      return !d.is_text && d.colour == colour && in_column(d, 2) && d.points == samples;
                    }),
              1u);
  }

  // Each trajectory picture: 5 outlines labelled with their times, and each robot's path through every sample.
  for (const Campaign* campaign : {&*a, &*b}) {
    SCOPED_TRACE(campaign->protocol);
    const auto drawn = read_svg(dir_ / (campaign->protocol + "-trajectory.svg"));
    const std::size_t samples = campaign->outcomes[0].trajectory.size();
    EXPECT_EQ(count(drawn, [](const Drawn& d) { return d.is_text && d.text.rfind("t = ", 0) == 0; }), 5u);
    EXPECT_EQ(count(drawn, [](const Drawn& d) { return !d.is_text && d.colour == "#D62728" && d.points == 5; }), 1u);
    EXPECT_EQ(count(drawn, [&](const Drawn& d) { return !d.is_text && d.colour == blue && d.points == samples; }), 1u);
    EXPECT_EQ(count(drawn, [&](const Drawn& d) { return !d.is_text && d.colour == orange && d.points == samples; }),
              1u);
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ / "index.html"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "outcomes.png"));
}

}  // namespace
}  // namespace iinv::sim
