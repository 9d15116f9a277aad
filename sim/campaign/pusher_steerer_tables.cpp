#include "sim/campaign/pusher_steerer_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#ifdef IINV_SIM_HAVE_PLOT
#include "plot/plot.hpp"
#endif

namespace iinv::sim {

namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// (w, l, mass) -> radius -> degrees of each run, in trial order.
using ArcCases = std::map<std::tuple<double, double, double>, std::map<double, std::vector<double>>>;

ArcCases arc_cases(const nlohmann::json& results) {
  ArcCases cases;
  for (const auto& trial : results.at("trials"))
    cases[{trial.at("box_w_m").get<double>(), trial.at("box_l_m").get<double>(), trial.at("box_mass_kg").get<double>()}]
         [trial.at("radius_m").get<double>()]
             .push_back(trial.at("degrees").get<double>());
  return cases;
}

std::string box_name(const std::tuple<double, double, double>& box) {
  const auto [w, l, mass] = box;
  return fixed(100 * w, 0) + "x" + fixed(100 * l, 0) + " cm " + fixed(mass, 0) + " kg";
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

}  // namespace

std::vector<std::vector<std::string>> arc_table(const nlohmann::json& results) {
  std::vector<std::vector<std::string>> rows{{"box", "radius [mm]", "degrees per run", "mean", "sd", "endings"}};
  // Boxes in the paper's order (the order of the trials), not the map's.
  std::vector<std::tuple<double, double, double>> order;
  std::map<std::tuple<double, double, double, double>, std::map<std::string, int>> endings;
  for (const auto& trial : results.at("trials")) {
    const std::tuple box{trial.at("box_w_m").get<double>(), trial.at("box_l_m").get<double>(),
                         trial.at("box_mass_kg").get<double>()};
    if (std::find(order.begin(), order.end(), box) == order.end()) order.push_back(box);
    const auto [w, l, mass] = box;
    endings[{w, l, mass, trial.at("radius_m").get<double>()}][trial.value("ending", std::string("?"))] += 1;
  }
  const ArcCases cases = arc_cases(results);
  for (const auto& box : order)
    for (const auto& [radius, degrees] : cases.at(box)) {
      std::string runs;
      double squares = 0.0;
      const double average = mean(degrees);
      for (double d : degrees) {
        runs += (runs.empty() ? "" : " ") + fixed(d, 0);
        squares += (d - average) * (d - average);
      }
      const double sd = degrees.size() > 1 ? std::sqrt(squares / static_cast<double>(degrees.size() - 1)) : 0.0;
      const auto [w, l, mass] = box;
      std::string why;
      for (const auto& [ending, count] : endings[{w, l, mass, radius}])
        why += (why.empty() ? "" : ", ") + std::to_string(count) + " " + ending;
      rows.push_back({box_name(box), fixed(1000 * radius, 0), runs, fixed(average, 0), fixed(sd, 0), why});
    }
  return rows;
}

std::vector<std::vector<std::string>> scurve_table(const nlohmann::json& results) {
  std::vector<std::vector<std::string>> rows{
      {"modes", "completed", "achieved radius [m] per run", "mean distance [m]", "outside band", "widest |mode - 8|"}};
  std::map<std::string, std::vector<const nlohmann::json*>> by_modes;
  std::vector<std::string> order;
  for (const auto& trial : results.at("trials")) {
    const std::string modes = trial.at("modes").get<std::string>();
    if (!by_modes.count(modes)) order.push_back(modes);
    by_modes[modes].push_back(&trial);
  }
  for (const auto& modes : order) {
    int completed = 0;
    std::string radii;
    std::vector<double> distances, outside;
    int widest = 0;
    for (const nlohmann::json* trial : by_modes[modes]) {
      outside.push_back(trial->value("outside_band_fraction", 0.0));
      widest = std::max(widest, trial->value("widest_mode_offset", 0));
      completed += trial->at("completed").get<bool>() ? 1 : 0;
      radii += (radii.empty() ? "" : " ") + fixed(trial->at("achieved_radius_m").get<double>(), 2);
      distances.push_back(trial->at("distance_m").get<double>());
    }
    rows.push_back({modes, std::to_string(completed) + "/" + std::to_string(by_modes[modes].size()), radii,
                    fixed(mean(distances), 2), fixed(100 * mean(outside), 1) + " %", std::to_string(widest)});
  }
  return rows;
}

std::string format_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], row[c].size());
    }
  std::ostringstream out;
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c)
      out << row[c] << std::string(widths[c] - row[c].size() + (c + 1 < row.size() ? 2 : 0), ' ');
    out << "\n";
  }
  return out.str();
}

bool write_arc_plot(const nlohmann::json& results, const std::filesystem::path& path, std::string& error) {
#ifdef IINV_SIM_HAVE_PLOT
  try {
    plot::Figure figure;
    figure.height_pixels = 900;
    plot::Panel table;
    table.title = "Pusher/Steerer arc endurance (cap 1440 deg)";
    table.table_rows = arc_table(results);
    plot::Panel curves;
    curves.title = "arc before control is lost: mean (line) and every run (markers)";
    curves.x_label = "turning radius [mm] (boxes drawn 40 mm apart)";
    curves.y_label = "degrees";
    const ArcCases cases = arc_cases(results);
    std::size_t index = 0;
    for (const auto& [box, by_radius] : cases) {
      // Each box's points shifted sideways so that equal values (capped runs) of different boxes stay visible.
      const double shift = 40.0 * (static_cast<double>(index) - (static_cast<double>(cases.size()) - 1) / 2);
      const auto colour = static_cast<plot::Colour>(1 + index % 10);
      std::vector<double> xs, ys, run_xs, run_ys;
      for (const auto& [radius, degrees] : by_radius) {
        xs.push_back(1000 * radius + shift);
        ys.push_back(mean(degrees));
        for (double d : degrees) {
          run_xs.push_back(1000 * radius + shift);
          run_ys.push_back(d);
        }
      }
      curves.series.push_back(plot::line_series(xs, ys, box_name(box), colour));
      curves.series.push_back(plot::scatter_series(run_xs, run_ys, {}, colour, plot::Marker::circle));
      ++index;
    }
    figure.panels = {std::move(table), std::move(curves)};
    plot::write_figure(figure, path);
    return true;
  } catch (const std::exception& failure) {
    error = failure.what();
    return false;
  }
#else
  (void)results;
  (void)path;
  error = "this build has no plotting (iinv_plot)";
  return false;
#endif
}

}  // namespace iinv::sim
