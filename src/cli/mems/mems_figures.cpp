#include "cli/mems/mems_figures.hpp"

#include <array>
#include <cmath>
#include <iostream>
#include <numbers>

namespace iinv::cli {

namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

void potential_panel(plot::Figure& figure, const mems::DeviceAnalysis& analysis, const std::string& title) {
  auto& panel =
      figure.add_panel(title, "line angle theta in the part frame [rad]",
                       analysis.model.device == mems::Device::gripper ? "jaw distance [m]" : "potential U [m^3]");
  std::vector<double> xs, ys;
  for (int i = 0; i <= 720; ++i) {
    xs.push_back(pi * i / 720.0);
    ys.push_back(analysis.model.potential(xs.back()));
  }
  panel.series.push_back(plot::line_series(xs, ys, "U(theta)"));
  std::vector<double> stable_x, stable_y, unstable_x, unstable_y;
  for (const auto& e : analysis.equilibria) {
    (e.stable ? stable_x : unstable_x).push_back(e.angle);
    (e.stable ? stable_y : unstable_y).push_back(e.potential);
  }
  panel.series.push_back(plot::scatter_series(stable_x, stable_y, "stable", plot::Colour::green, plot::Marker::circle));
  panel.series.push_back(
      plot::scatter_series(unstable_x, unstable_y, "unstable", plot::Colour::red, plot::Marker::cross));
}

void squeeze_function_panel(plot::Figure& figure, const mems::SqueezeFunction& function) {
  auto& panel = figure.add_panel("squeeze function s(theta)", "start angle [rad]", "final angle [rad]");
  std::vector<double> edges, values;
  for (long k = 0; function.unstable(k) < pi + function.unstable(0); ++k) {
    edges.push_back(function.unstable(k));
    values.push_back(function.stable(k));
  }
  edges.push_back(function.unstable(static_cast<long>(values.size())));
  panel.series.push_back(plot::step_series(edges, values, "s", plot::Colour::blue));
}

plot::Figure plan_trials_figure(const mems::ArrayGeometry& array, const mems::Polygon& part, const mems::Plan& plan,
                                const mems::PlanTrials& runs) {
  plot::Figure figure;
  figure.columns = static_cast<int>(plan.length()) + 1;
  // Square panels of 500 px in coordinates relative to the array's centre, so the tick labels stay short.
  figure.width_pixels = 500 * figure.columns;
  figure.height_pixels = 500;
  const mems::Point origin = array.centre();
  const double reach = 1e3 * 1.6 * part.radius();
  for (std::size_t step = 0; step <= plan.length(); ++step) {
    auto& panel = figure.add_panel(step == 0 ? std::string("random starts") : "after squeeze " + std::to_string(step),
                                   "x from the array centre [mm]", "y [mm]");
    panel.equal_aspect = true;
    panel.x_range = std::array<double, 2>{-reach, reach};
    panel.y_range = std::array<double, 2>{-reach, reach};
    panel.show_legend = false;
    for (std::size_t t = 0; t < runs.trials.size(); ++t) {
      std::vector<double> xs, ys;
      for (const mems::Point& p : mems::outline_at(part, runs.trials[t].poses[step])) {
        xs.push_back((p.x() - origin.x()) * 1e3);
        ys.push_back((p.y() - origin.y()) * 1e3);
      }
      panel.series.push_back(plot::polygon_series(xs, ys, "", static_cast<plot::Colour>(1 + t % 9)));
    }
    if (step > 0) {
      const double a = plan.line_angles[step - 1], r = 1e3 * 1.5 * part.radius();
      auto line = plot::line_series({-r * std::cos(a), r * std::cos(a)}, {-r * std::sin(a), r * std::sin(a)}, "",
                                    plot::Colour::red);
      line.dashed = true;
      panel.series.push_back(line);
    }
  }
  return figure;
}

plot::Figure sorting_figure(const mems::SortingResult& result) {
  plot::Figure figure;
  auto& panel = figure.add_panel(result.found ? "widths across the last squeeze line" : "no separating program found",
                                 "width [mm]", "part (index)");
  for (std::size_t i = 0; i < result.intervals.size(); ++i) {
    const auto& interval = result.intervals[i];
    const double y = static_cast<double>(i);
    panel.series.push_back(plot::line_series({1e3 * interval.narrowest, 1e3 * interval.widest}, {y, y}, interval.part,
                                             static_cast<plot::Colour>(1 + i % 9)));
  }
  for (double gate : result.gate_widths) {
    auto slot = plot::line_series({1e3 * gate, 1e3 * gate}, {-0.5, static_cast<double>(result.intervals.size()) - 0.5},
                                  "", plot::Colour::red);
    slot.dashed = true;
    panel.series.push_back(slot);
  }
  if (result.intervals.empty())
    panel.series.push_back(plot::line_series({0.0, 1.0}, {0.0, 0.0}, "", plot::Colour::red));
  return figure;
}

bool write_picture(const plot::Figure& figure, const std::string& path) {
  if (path.empty()) return true;
  try {
    plot::write_figure(figure, path);
  } catch (const plot::PlotError& error) {
    std::cerr << error.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace iinv::cli
