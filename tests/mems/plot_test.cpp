// Tests of the PLplot wrapper: files appear atomically, invalid figures are rejected before PLplot runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "plot/plot.hpp"

namespace {

// One directory per test: ctest runs the tests in parallel, and one test's temporary file must not show
// up in another's check that none is left behind.
std::filesystem::path scratch_directory() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  auto directory = std::filesystem::temp_directory_path() / ("iinv_plot_test_" + test);
  std::filesystem::create_directories(directory);
  return directory;
}

iinv::plot::Figure sample_figure() {
  using namespace iinv::plot;
  Figure figure;
  figure.columns = 2;
  auto& lines = figure.add_panel("line, step, scatter", "x [m]", "y [m]");
  lines.series.push_back(line_series({0, 1, 2, 3}, {0, 1, 4, 9}, "square #1", Colour::blue));
  lines.series.push_back(step_series({0, 1, 2, 3}, {1, 3, 2}, "step", Colour::orange));
  lines.series.push_back(scatter_series({0.5, 1.5}, {2, 5}, "points", Colour::green, Marker::cross));
  lines.series.push_back(vertical_lines_series({1.0, 2.0}, "marks"));
  lines.annotations.push_back({2.0, 8.0, "note", Colour::red});
  auto& shape = figure.add_panel("polygon", "x", "y");
  shape.equal_aspect = true;
  shape.series.push_back(polygon_series({0, 2, 1}, {0, 0, 1.5}, "triangle", Colour::purple, true, Marker::square));
  auto& histogram = figure.add_panel("histogram", "value", "count");
  histogram.series.push_back(histogram_series({0.1, 0.2, 0.2, 0.9, 1.0}, 4, "h"));
  auto& table = figure.add_panel("table");
  table.table_rows = {{"name", "value"}, {"a", "1"}, {"b", "2"}};
  return figure;
}

TEST(Plot, WritesSvgAndPng) {
  for (const char* name : {"sample.svg", "sample.png"}) {
    const auto path = scratch_directory() / name;
    std::filesystem::remove(path);
    iinv::plot::write_figure(sample_figure(), path);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_GT(std::filesystem::file_size(path), 1000u) << path;
  }
  std::ifstream svg(scratch_directory() / "sample.svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  // No temporary file is left behind.
  for (const auto& entry : std::filesystem::directory_iterator(scratch_directory()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

// The strings of an SVG's <tspan> elements, with PLplot's one-entity-per-character encoding (&#xNN;) decoded.
std::vector<std::string> svg_texts(const std::string& svg) {
  std::vector<std::string> texts;
  for (std::size_t at = svg.find("<tspan"); at != std::string::npos; at = svg.find("<tspan", at + 1)) {
    const std::size_t open = svg.find('>', at), close = svg.find("</tspan>", at);
    std::string text;
    for (std::size_t i = open + 1; i < close;) {
      if (svg.compare(i, 3, "&#x") == 0) {
        const std::size_t end = svg.find(';', i);
        text += static_cast<char>(std::stoi(svg.substr(i + 3, end - i - 3), nullptr, 16));
        i = end + 1;
      } else {
        text += svg[i++];
      }
    }
    texts.push_back(text);
  }
  return texts;
}

TEST(Plot, SvgHoldsTheFiguresTextsAndShapes) {
  // Every title, axis label, legend label (with its literal '#'), annotation and table cell of sample_figure() is
  // written as text.
  const auto path = scratch_directory() / "structure.svg";
  iinv::plot::write_figure(sample_figure(), path);
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string svg = buffer.str();
  const auto texts = svg_texts(svg);
  for (const char* expected : {"line, step, scatter", "x [m]", "y [m]", "polygon", "histogram", "value", "count",
                               "square #1", "step", "points", "note", "triangle", "name", "a", "b", "2"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), expected), texts.end()) << expected;
  EXPECT_EQ(svg.find("<svg"), svg.rfind("<svg"));  // one document
}

TEST(Plot, RejectsInvalidFigures) {
  using namespace iinv::plot;
  Figure empty;
  EXPECT_THROW(write_figure(empty, scratch_directory() / "empty.svg"), PlotError);
  Figure mismatched;
  mismatched.add_panel("bad").series.push_back(line_series({0, 1}, {0}));
  EXPECT_THROW(write_figure(mismatched, scratch_directory() / "bad.svg"), PlotError);
  Figure not_finite;
  not_finite.add_panel("nan").series.push_back(line_series({0, 1}, {0, std::nan("")}));
  EXPECT_THROW(write_figure(not_finite, scratch_directory() / "nan.svg"), PlotError);
  EXPECT_THROW(write_figure(sample_figure(), scratch_directory() / "x.bmp"), PlotError);
  EXPECT_THROW(write_figure(sample_figure(), "/nonexistent-directory/x.svg"), PlotError);
  EXPECT_THROW(histogram_series({1.0}, 0), PlotError);
}

TEST(Plot, HistogramCountsEveryValueOnce) {
  // Values 0.1, 0.2, 0.2 fall in bin [0, 0.25), 0.9 and 1.0 (top edge) in [0.75, 1]: counted by hand.
  auto series = iinv::plot::histogram_series({0.1, 0.2, 0.2, 0.9, 1.0}, 4, "", iinv::plot::Colour::blue,
                                             std::array<double, 2>{0.0, 1.0});
  ASSERT_EQ(series.y.size(), 10u);  // axis, 2 points per bar, axis
  EXPECT_DOUBLE_EQ(series.y[1], 3.0);
  EXPECT_DOUBLE_EQ(series.y[3], 0.0);
  EXPECT_DOUBLE_EQ(series.y[7], 2.0);
}

}  // namespace
