#include "sim/commands/pusher_steerer_tables.hpp"

#include <algorithm>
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
  std::vector<std::vector<std::string>> rows{{"box", "radius [mm]", "degrees per run", "mean", "capped"}};
  // Boxes in the paper's order (the order of the trials), not the map's.
  std::vector<std::tuple<double, double, double>> order;
  for (const auto& trial : results.at("trials")) {
    const std::tuple box{trial.at("box_w_m").get<double>(), trial.at("box_l_m").get<double>(),
                         trial.at("box_mass_kg").get<double>()};
    if (std::find(order.begin(), order.end(), box) == order.end()) order.push_back(box);
  }
  const ArcCases cases = arc_cases(results);
  for (const auto& box : order)
    for (const auto& [radius, degrees] : cases.at(box)) {
      std::string runs;
      int capped = 0;
      for (double d : degrees) {
        runs += (runs.empty() ? "" : " ") + fixed(d, 0);
        capped += d >= 1440.0 - 1e-6 ? 1 : 0;
      }
      rows.push_back({box_name(box), fixed(1000 * radius, 0), runs, fixed(mean(degrees), 0),
                      std::to_string(capped) + "/" + std::to_string(degrees.size())});
    }
  return rows;
}

std::vector<std::vector<std::string>> scurve_table(const nlohmann::json& results) {
  std::vector<std::vector<std::string>> rows{{"modes", "completed", "achieved radius [m] per run", "mean distance [m]"}};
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
    std::vector<double> distances;
    for (const nlohmann::json* trial : by_modes[modes]) {
      completed += trial->at("completed").get<bool>() ? 1 : 0;
      radii += (radii.empty() ? "" : " ") + fixed(trial->at("achieved_radius_m").get<double>(), 2);
      distances.push_back(trial->at("distance_m").get<double>());
    }
    rows.push_back({modes, std::to_string(completed) + "/" + std::to_string(by_modes[modes].size()), radii,
                    fixed(mean(distances), 2)});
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
    plot::Panel& table = figure.add_panel("Pusher/Steerer arc endurance (cap 1440 deg)");
    table.table_rows = arc_table(results);
    plot::Panel& curves = figure.add_panel("mean arc before control is lost", "turning radius [mm]", "degrees");
    std::size_t colour = 1;
    for (const auto& [box, by_radius] : arc_cases(results)) {
      std::vector<double> xs, ys;
      for (const auto& [radius, degrees] : by_radius) {
        xs.push_back(1000 * radius);
        ys.push_back(mean(degrees));
      }
      plot::Series series = plot::line_series(xs, ys, box_name(box), static_cast<plot::Colour>(colour++ % 11));
      series.marker = plot::Marker::circle;
      curves.series.push_back(series);
    }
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
