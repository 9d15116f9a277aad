#include "sim/campaign/report.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#ifdef IINV_SIM_HAVE_PLOT
#include "plot/plot.hpp"
#endif

namespace iinv::sim {

namespace {

#ifdef IINV_SIM_HAVE_PLOT
plot::Colour colour_of(std::size_t i) { return static_cast<plot::Colour>(1 + i % 10); }

// The object's outline at a pose (length along its x axis).
plot::Series outline(const Pose2& pose, const ScenarioSettings& s, plot::Colour colour, bool filled) {
  std::vector<double> xs, ys;
  const double hx = s.object_length / 2, hy = s.object_width / 2;
  for (Vec2 corner : {Vec2{-hx, -hy}, Vec2{hx, -hy}, Vec2{hx, hy}, Vec2{-hx, hy}}) {
    const Vec2 p = rotate(corner, pose.theta);
    xs.push_back(pose.x + p.x);
    ys.push_back(pose.y + p.y);
  }
  return plot::polygon_series(xs, ys, {}, colour, filled);
}

plot::Series circle(const Pose2& pose, double radius, plot::Colour colour) {
  std::vector<double> xs, ys;
  for (int k = 0; k < 24; ++k) {
    xs.push_back(pose.x + radius * std::cos(k * std::numbers::pi / 12));
    ys.push_back(pose.y + radius * std::sin(k * std::numbers::pi / 12));
  }
  return plot::polygon_series(xs, ys, {}, colour, false);
}

// Each picture as SVG (vector, and what tests/sim/report_test.cpp reads back) and PNG (for the page).
std::string write_picture(const std::filesystem::path& dir, const std::string& stem, const plot::Figure& figure) {
  plot::write_figure(figure, dir / (stem + ".svg"));
  plot::write_figure(figure, dir / (stem + ".png"));
  return stem + ".png";
}

std::string trajectory_picture(const std::filesystem::path& dir, const ScenarioSettings& s, const Campaign& c) {
  if (c.outcomes.empty() || c.outcomes[0].trajectory.size() < 2) return {};
  const auto& samples = c.outcomes[0].trajectory;
  plot::Figure figure;
  plot::Panel& panel =
      figure.add_panel(c.protocol + ", trial 0: object and robots (outlines at the times shown)", "x [m]", "y [m]");
  panel.equal_aspect = true;
  const std::size_t snapshots = std::min<std::size_t>(5, samples.size());
  for (std::size_t k = 0; k < snapshots; ++k) {
    const auto& sample = samples[k * (samples.size() - 1) / (snapshots - 1)];
    panel.series.push_back(
        outline(sample.object, s, k + 1 == snapshots ? plot::Colour::red : plot::Colour::grey, false));
    for (const Pose2& robot : sample.robots) panel.series.push_back(circle(robot, 0.15, plot::Colour::grey));
    // At the outline's +x+y corner, which turns with the object (labels at the centre overlapped).
    const Vec2 corner = rotate({s.object_length / 2, s.object_width / 2}, sample.object.theta);
    panel.annotations.push_back(
        {sample.object.x + corner.x, sample.object.y + corner.y, fmt::format("t = {:.1f} s", sample.time)});
  }
  std::vector<double> ox, oy;
  for (const auto& sample : samples) {
    ox.push_back(sample.object.x);
    oy.push_back(sample.object.y);
  }
  panel.series.push_back(plot::line_series(ox, oy, "object centre", plot::Colour::black));
  for (std::size_t r = 0; r < samples[0].robots.size(); ++r) {
    std::vector<double> rx, ry;
    for (const auto& sample : samples)
      if (r < sample.robots.size()) {
        rx.push_back(sample.robots[r].x);
        ry.push_back(sample.robots[r].y);
      }
    panel.series.push_back(plot::line_series(rx, ry, "robot " + std::to_string(r + 1), colour_of(r)));
  }
  return write_picture(dir, c.protocol + "-trajectory", figure);
}

std::string outcome_pictures(const std::filesystem::path& dir, const std::vector<Campaign>& campaigns) {
  // The panels are filled before they go into the figure: a reference returned by add_panel would dangle
  // once the next add_panel grows Figure::panels.
  auto titled = [](std::string title, std::string x_label, std::string y_label) {
    plot::Panel panel;
    panel.title = std::move(title);
    panel.x_label = std::move(x_label);
    panel.y_label = std::move(y_label);
    return panel;
  };
  plot::Panel scatter = titled("final configurations", "dx [m]", "dy [m]");
  plot::Panel histogram = titled("final rotation", "rotation [deg]", "trials");
  plot::Panel curves = titled("rotation over time (trial 0)", "t [s]", "rotation [deg]");
  for (std::size_t i = 0; i < campaigns.size(); ++i) {
    std::vector<double> xs, ys, thetas;
    for (const auto& o : campaigns[i].outcomes) {
      xs.push_back(o.final_displacement.x);
      ys.push_back(o.final_displacement.y);
      thetas.push_back(degrees(o.final_displacement.theta));
    }
    if (xs.empty()) continue;
    scatter.series.push_back(plot::scatter_series(xs, ys, campaigns[i].protocol, colour_of(i)));
    histogram.series.push_back(
        plot::histogram_series(thetas, 24, campaigns[i].protocol, colour_of(i), {{-200.0, 200.0}}));
    const auto& curve = campaigns[i].outcomes[0].rotation_curve;
    if (curve.size() >= 2) {
      std::vector<double> ts, rs;
      for (const auto& [t, r] : curve) {
        ts.push_back(t);
        rs.push_back(degrees(r));
      }
      curves.series.push_back(plot::line_series(ts, rs, campaigns[i].protocol, colour_of(i)));
    }
  }
  plot::Figure figure;
  figure.columns = 3;
  figure.width_pixels = 1500;
  figure.height_pixels = 500;
  figure.panels = {std::move(scatter), std::move(histogram), std::move(curves)};
  return write_picture(dir, "outcomes", figure);
}
#endif

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

void write_report(const std::string& directory, const ScenarioSettings& settings,
                  const std::vector<Campaign>& campaigns, const std::vector<EquivalenceResult>& comparisons) {
  try {
    const std::filesystem::path dir(directory);
    std::filesystem::create_directories(dir);
    std::vector<std::string> pictures;
#ifdef IINV_SIM_HAVE_PLOT
    for (const auto& c : campaigns)
      if (auto name = trajectory_picture(dir, settings, c); !name.empty()) pictures.push_back(name);
    pictures.push_back(outcome_pictures(dir, campaigns));
#endif
    std::ostringstream html;
    html << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>iinv sim: " << escape(settings.name)
         << "</title></head><body>\n<h1>Scenario " << escape(settings.name) << "</h1>\n<table border=\"1\">"
         << "<tr><th>protocol</th><th>trials</th><th>reached goal</th><th>converged</th><th>signature "
            "violations</th></tr>\n";
    for (const auto& c : campaigns)
      html << "<tr><td>" << escape(c.protocol) << "</td><td>" << c.outcomes.size() << "</td><td>" << c.reached_goal
           << "</td><td>" << c.converged << "</td><td>" << c.violations.size() << "</td></tr>\n";
    html << "</table>\n";
    for (const auto& r : comparisons) {
      html << "<p>" << r.trials << " trials per side (minimum " << r.minimum_trials << "): success difference CI ["
           << r.success_difference.low << ", " << r.success_difference.high << "], margin " << settings.success_margin
           << " (" << verdict_name(r.success_verdict) << "); robust Hausdorff " << r.statistic << ", CI ["
           << r.interval.low << ", " << r.interval.high << "], epsilon " << settings.epsilon << " ("
           << verdict_name(r.configuration_verdict) << "); energy p = " << r.energy.p_value << ": <b>"
           << verdict_name(r.verdict) << "</b></p>\n";
      if (r.verdict == Verdict::inconclusive)
        html << "<p>" << escape(r.reason) << ": about " << r.trials_needed << " trials per side would decide it.</p>\n";
    }
    for (const auto& p : pictures) html << "<p><img src=\"" << escape(p) << "\" alt=\"" << escape(p) << "\"></p>\n";
    html << "</body></html>\n";
    const auto temporary = dir / ("index.html.tmp" + std::to_string(getpid()));
    {
      std::ofstream out(temporary);
      out << html.str();
    }
    std::filesystem::rename(temporary, dir / "index.html");
  } catch (const std::exception& error) {
    std::cerr << "warning: report not written: " << error.what() << "\n";
  }
}

}  // namespace iinv::sim
