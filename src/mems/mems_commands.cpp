// The `iinv mems` subcommands (mems_commands.hpp): thin wrappers that load parts, call the library, print, plot.
#include "mems_commands.hpp"

#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "mems/actuator_array.hpp"
#include "mems/array_error.hpp"
#include "mems/array_slack.hpp"
#include "mems/equilibria.hpp"
#include "mems/gripper.hpp"
#include "mems/part_io.hpp"
#include "mems/planner.hpp"
#include "mems/sorting.hpp"
#include "plot/plot.hpp"

namespace iinv::mems {
namespace {

constexpr double pi = std::numbers::pi;

struct CommonOptions {
  std::vector<std::string> part_names;
  std::string polygon_file;
  std::string device = "squeeze";
  std::string format = "text";
  std::string output;
  double slack = -1.0;
};

[[noreturn]] void fail(int code, const std::string& message) {
  if (!message.empty()) std::cerr << message << "\n";
  throw CLI::RuntimeError(code);
}

void add_common(CLI::App& command, CommonOptions& options) {
  command.add_option("--part", options.part_names, "part declared in the spec files (repeatable for sort)");
  command.add_option("--polygon", options.polygon_file,
                     "JSON part file: {\"units\": \"mm\", \"polygon\": [[x, y], ...]}");
  command.add_option("--device", options.device, "squeeze or gripper")->check(CLI::IsMember({"squeeze", "gripper"}));
  command.add_option("--format", options.format, "text or json")->check(CLI::IsMember({"text", "json"}));
  command.add_option("-o,--output", options.output, "picture to write (.svg or .png)");
  command.add_option("--slack", options.slack, "angular slack of each squeeze (rad); default 1e-3 of a period");
}

std::vector<std::pair<std::string, Polygon>> load_parts(const CommonOptions& options, const MemsPartLookup& lookup) {
  std::vector<PartDescription> raw;
  std::string error;
  if (!options.polygon_file.empty()) {
    auto parts = read_parts_file(options.polygon_file, error);
    if (!parts) fail(2, error);
    raw = *parts;
  }
  for (const std::string& name : options.part_names) {
    if (!lookup) fail(2, "--part " + name + ": no spec files are loaded; use --polygon FILE.json");
    auto vertices = lookup(name, error);
    if (!vertices) fail(2, "--part " + name + ": " + error);
    raw.push_back({name, *vertices, 0, 0});
  }
  if (raw.empty()) fail(2, "give a part: --part NAME or --polygon FILE.json");
  std::vector<std::pair<std::string, Polygon>> parts;
  const std::string source = options.polygon_file.empty() ? std::string("--part") : options.polygon_file;
  for (const auto& description : raw) {
    PolygonResult result = validate_polygon(description.vertices);
    const std::string where = description.line > 0 ? source + ":" + std::to_string(description.line) + ":" +
                                                         std::to_string(description.column)
                                                   : source;
    if (!result.polygon) fail(2, where + ": part '" + description.name + "': " + result.error);
    for (const auto& note : result.normalisations)
      std::cerr << where << ": part '" << description.name << "': note: " << note << "\n";
    parts.emplace_back(description.name, *result.polygon);
  }
  return parts;
}

Device device_of(const CommonOptions& options) {
  return options.device == "gripper" ? Device::gripper : Device::squeeze_field;
}

void write_picture(const plot::Figure& figure, const std::string& path) {
  if (path.empty()) return;
  try {
    plot::write_figure(figure, path);
  } catch (const plot::PlotError& error) {
    fail(2, error.what());
  }
}

void potential_panel(plot::Figure& figure, const DeviceAnalysis& analysis, const std::string& title) {
  auto& panel = figure.add_panel(title, "line angle theta in the part frame [rad]",
                                 analysis.model.device == Device::gripper ? "jaw distance [m]" : "potential U [m^3]");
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

void squeeze_function_panel(plot::Figure& figure, const SqueezeFunction& function) {
  auto& panel = figure.add_panel("squeeze function s(theta)", "start angle [rad]", "final angle [rad]");
  std::vector<double> edges, values;
  for (long k = 0; function.unstable(k) < pi + function.unstable(0); ++k) {
    edges.push_back(function.unstable(k));
    values.push_back(function.stable(k));
  }
  edges.push_back(function.unstable(static_cast<long>(values.size())));
  panel.series.push_back(plot::step_series(edges, values, "s", plot::Colour::blue));
}

void run_equilibria(const CommonOptions& options, const MemsPartLookup& lookup) {
  const auto parts = load_parts(options, lookup);
  nlohmann::json out = nlohmann::json::array();
  plot::Figure figure;
  for (const auto& [name, part] : parts) {
    const DeviceAnalysis analysis = analyse(part, device_of(options));
    nlohmann::json entry{{"part", name}, {"device", device_name(device_of(options))}, {"period_rad", analysis.period}};
    for (const auto& e : analysis.equilibria)
      entry["equilibria"].push_back({{"angle_rad", e.angle}, {"stable", e.stable}, {"potential", e.potential}});
    out.push_back(entry);
    if (options.format == "text") {
      std::cout << name << " (" << device_name(device_of(options)) << "): symmetry period " << analysis.period
                << " rad\n";
      for (const auto& e : analysis.equilibria)
        std::cout << "  " << (e.stable ? "stable  " : "unstable") << " theta = " << e.angle
                  << " rad  U = " << e.potential << "\n";
    }
    potential_panel(figure, analysis, name + ": potential and equilibria");
  }
  if (options.format == "json") std::cout << out.dump(2) << "\n";
  write_picture(figure, options.output);
}

void run_plan(const CommonOptions& options, const MemsPartLookup& lookup, int cells) {
  const auto parts = load_parts(options, lookup);
  int code = 0;
  nlohmann::json out = nlohmann::json::array();
  plot::Figure figure;
  figure.columns = 2;
  for (const auto& [name, part] : parts) {
    const DeviceAnalysis analysis = analyse(part, device_of(options));
    Plan plan;
    if (analysis.squeeze_function) {
      plan =
          plan_orientation(*analysis.squeeze_function, options.slack > 0 ? std::optional(options.slack) : std::nullopt);
      squeeze_function_panel(figure, *analysis.squeeze_function);
    } else {
      plan.reason = "no finite plan: " + analysis.error;
    }
    potential_panel(figure, analysis, name + ": potential");
    const BroadcastBudget budget =
        broadcast_budget(array_with_cells(cells), static_cast<std::int64_t>(plan.length()), plan.slack);
    nlohmann::json entry{{"part", name},
                         {"device", device_name(device_of(options))},
                         {"exists", plan.exists},
                         {"length", plan.length()},
                         {"length_bound", plan.length_bound},
                         {"linear_bound", plan.linear_bound},
                         {"linear_bound_proven", plan.stable_count <= 2},
                         {"line_angles_rad", plan.line_angles},
                         {"final_orientation_rad", plan.final_orientation},
                         {"period_rad", plan.period},
                         {"slack_rad", plan.slack},
                         {"broadcast_bits_per_step", budget.bits_per_step},
                         {"broadcast_total_bits", budget.total_bits},
                         {"array_cells", cells}};
    if (!plan.exists) {
      entry["reason"] = plan.reason;
      code = 1;
    }
    out.push_back(entry);
    if (options.format == "text") {
      if (!plan.exists) {
        std::cout << name << ": " << plan.reason << "\n";
        continue;
      }
      // The linear bound (stable angles) holds for zero slack: proven up to two stable angles, Goldberg's conjecture
      // beyond (docs/mems.md, "Plan length"); the quadratic one is proven at any slack.
      std::cout << name << ": plan of " << plan.length() << " squeezes (linear bound " << plan.linear_bound
                << " at zero slack, " << (plan.stable_count <= 2 ? "proven" : "conjectured") << "; proven bound "
                << plan.length_bound << "), angles [rad]:";
      for (double a : plan.line_angles) std::cout << " " << a;
      std::cout << "\n  final orientation " << plan.final_orientation << " rad modulo " << plan.period << "; broadcast "
                << budget.bits_per_step << " bits per step on " << cells << " cells, " << budget.total_bits
                << " in all\n";
    }
  }
  if (options.format == "json") std::cout << out.dump(2) << "\n";
  write_picture(figure, options.output);
  if (code != 0) throw CLI::RuntimeError(code);
}

void run_simulate(const CommonOptions& options, const MemsPartLookup& lookup, int cells, std::uint64_t seed, int trials,
                  const std::vector<double>& angles) {
  const auto parts = load_parts(options, lookup);
  const auto& [name, part] = parts.front();
  const ArrayGeometry array = array_with_cells(cells);
  // Agreement within the array's derived angular error for this part (array_slack.hpp, docs/mems.md); the plan's
  // slack defaults to the same, so that each squeeze is robust to the array's discretisation.
  const double tolerance = array_angle_error(array, part, analyse(part, Device::squeeze_field)).angle;
  Plan plan = plan_orientation(part, Device::squeeze_field, options.slack > 0 ? options.slack : tolerance);
  // --angles runs a given program instead, e.g. one found on the array's own rests (docs/mems.md, "Ratchet outliers").
  for (double a : angles)
    if (!std::isfinite(a)) fail(2, "--angles: every squeeze angle must be a finite number of radians");
  if (!angles.empty() && plan.period > 0.0) {
    plan.line_angles = angles;
    plan.exists = true;
  }
  if (!plan.exists) fail(1, name + ": " + plan.reason);
  if (2 * part.radius() > std::min(array.columns * array.cell_width, array.rows * array.cell_height))
    fail(2, name + ": the part does not fit on an array of " + std::to_string(cells) + " cells");
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi);
  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> finals;
  std::vector<std::vector<Pose>> snapshots;
  int unsettled = 0;  // runs in which some squeeze had not come to rest by MotionSettings::max_steps
  // The array's wrench against the continuous field's at every step, and the worst-case bound (array_error.hpp).
  const ArrayErrorBound error_bound = array_error_bound(array, part);
  MotionSettings motion;
  motion.measure_error = true;
  double moment_error = 0.0, force_error = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    Pose pose{array.centre(), angle(generator)};
    std::vector<Pose> poses{pose};
    bool settled = true;
    for (double alpha : plan.line_angles) {
      const ArrayRun run = simulate_squeeze(array, part, pose, {alpha, 0.0}, motion);
      settled = settled && run.settled;
      moment_error = std::max(moment_error, run.largest_moment_error);
      force_error = std::max(force_error, run.largest_force_error);
      pose = run.final_pose;
      poses.push_back(pose);
    }
    if (!settled) ++unsettled;
    double final_angle = std::fmod(pose.angle, plan.period);
    if (final_angle < 0) final_angle += plan.period;
    finals.push_back(final_angle);
    runs.push_back({{"start_rad", poses.front().angle}, {"final_rad", final_angle}, {"settled", settled}});
    snapshots.push_back(poses);
  }
  double spread = 0.0;
  for (double f : finals) {
    const double gap = std::fmod(std::abs(f - finals.front()), plan.period);
    spread = std::max(spread, std::min(gap, plan.period - gap));
  }
  // Unsettled runs are counted, not failed: the settle test (actuator_array.hpp) also flags parts that rest on the
  // array beyond the continuous potential's inflection, which a weakly stiff part such as the ratchet can do.
  const bool agree = spread <= tolerance;
  const bool within_bound = moment_error <= error_bound.moment && force_error <= error_bound.force;
  if (options.format == "json") {
    const nlohmann::json discretisation{{"moment_bound_Nm", error_bound.moment},
                                        {"force_bound_N", error_bound.force},
                                        {"moment_scale_Nm", error_bound.moment_scale},
                                        {"relative_bound", error_bound.relative},
                                        {"boundary_cells", error_bound.boundary_cells},
                                        {"line_cells", error_bound.line_cells},
                                        {"largest_moment_error_Nm", moment_error},
                                        {"largest_force_error_N", force_error},
                                        {"within_bound", within_bound}};
    std::cout << nlohmann::json{{"part", name},
                                {"cells", array.cell_count()},
                                {"plan_rad", plan.line_angles},
                                {"plan_source", angles.empty() ? "planner" : "--angles"},
                                {"runs", runs},
                                {"spread_rad", spread},
                                {"tolerance_rad", tolerance},
                                {"unsettled_runs", unsettled},
                                {"agree", agree},
                                {"discretisation", discretisation}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << name << " on " << array.cell_count() << " cells (" << array.rows << " x " << array.columns
              << "), plan of " << plan.length() << " squeezes, " << trials
              << " random starts: final orientations spread " << spread << " rad (tolerance " << tolerance << "), "
              << unsettled
              << " runs not settled by the time limit: " << (agree ? "one orientation" : "NOT one orientation") << "\n";
    std::cout << "  discretisation: |M_array - M_continuous| <= " << error_bound.moment << " N m ("
              << error_bound.relative << " of the largest continuous moment " << error_bound.moment_scale
              << " N m), measured at most " << moment_error << " N m; |F| error <= " << error_bound.force
              << " N, measured " << force_error << " N" << (within_bound ? "" : ": BOUND VIOLATED") << "\n";
  }
  if (!options.output.empty()) {
    plot::Figure figure;
    figure.columns = static_cast<int>(plan.length()) + 1;
    // Square panels of 500 px in coordinates relative to the array's centre, so the tick labels stay short.
    figure.width_pixels = 500 * figure.columns;
    figure.height_pixels = 500;
    const Point origin = array.centre();
    const double reach = 1e3 * 1.6 * part.radius();
    for (std::size_t step = 0; step <= plan.length(); ++step) {
      auto& panel = figure.add_panel(step == 0 ? std::string("random starts") : "after squeeze " + std::to_string(step),
                                     "x from the array centre [mm]", "y [mm]");
      panel.equal_aspect = true;
      panel.x_range = std::array<double, 2>{-reach, reach};
      panel.y_range = std::array<double, 2>{-reach, reach};
      panel.show_legend = false;
      for (std::size_t t = 0; t < snapshots.size(); ++t) {
        std::vector<double> xs, ys;
        for (const Point& p : outline_at(part, snapshots[t][step])) {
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
    write_picture(figure, options.output);
  }
  if (!agree || !within_bound) throw CLI::RuntimeError(1);
}

void run_sort(const CommonOptions& options, const MemsPartLookup& lookup, double gate_tolerance, int bound, int grid) {
  const auto parts = load_parts(options, lookup);
  if (parts.size() < 2)
    fail(2, "sort needs at least two parts (a --polygon file with \"parts\": [...], or several --part)");
  const auto length = static_cast<std::size_t>(std::max(bound, 0));
  // Exact by default; --grid N runs the old grid search (the baseline) instead.
  const SortingResult result = grid > 0 ? find_sorting_program_grid(parts, gate_tolerance, length, grid)
                                        : find_sorting_program(parts, gate_tolerance, length);
  nlohmann::json out{{"found", result.found},
                     {"line_angles_rad", result.line_angles},
                     {"gate_widths_m", result.gate_widths},
                     {"length_bound", result.length_bound},
                     {"programs_tried", result.programs_tried},
                     {"search", grid > 0 ? "grid of " + std::to_string(grid) + " angles" : std::string("exact")},
                     {"exhaustive", result.exhaustive}};
  if (result.found) out["separation_m"] = result.separation;
  for (const auto& interval : result.intervals)
    out["intervals"].push_back(
        {{"part", interval.part}, {"narrowest_m", interval.narrowest}, {"widest_m", interval.widest}});
  if (!result.found) out["reason"] = result.reason;
  if (options.format == "json") {
    std::cout << out.dump(2) << "\n";
  } else if (result.found) {
    std::cout << "program of " << result.line_angles.size() << " squeezes (" << (grid > 0 ? "grid" : "exact")
              << " search, " << result.programs_tried << (grid > 0 ? " programs" : " outcomes")
              << " tried), angles [rad]:";
    for (double a : result.line_angles) std::cout << " " << a;
    std::cout << "\n  smallest gap between the parts' widths " << result.separation << " m\n";
    for (const auto& interval : result.intervals)
      std::cout << "  " << interval.part << ": width across the line " << interval.narrowest << " .. "
                << interval.widest << " m\n";
    for (double gate : result.gate_widths) std::cout << "  gate (slot width) " << gate << " m\n";
  } else {
    std::cout << result.reason << "\n";
  }
  if (!options.output.empty()) {
    // Each part's interval of widths across the last line, one row per part, with the slots between them.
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
      auto slot = plot::line_series({1e3 * gate, 1e3 * gate},
                                    {-0.5, static_cast<double>(result.intervals.size()) - 0.5}, "", plot::Colour::red);
      slot.dashed = true;
      panel.series.push_back(slot);
    }
    if (result.intervals.empty())
      panel.series.push_back(plot::line_series({0.0, 1.0}, {0.0, 0.0}, "", plot::Colour::red));
    write_picture(figure, options.output);
  }
  if (!result.found) throw CLI::RuntimeError(1);
}

}  // namespace

void register_mems_commands(CLI::App& mems_app, MemsPartLookup lookup) {
  auto shared_lookup = std::make_shared<MemsPartLookup>(std::move(lookup));
  mems_app.require_subcommand(1);

  auto equilibria_options = std::make_shared<CommonOptions>();
  auto* equilibria =
      mems_app.add_subcommand("equilibria", "stable and unstable orientations, symmetry period, potential plot");
  add_common(*equilibria, *equilibria_options);
  equilibria->callback([=] { run_equilibria(*equilibria_options, *shared_lookup); });

  auto plan_options = std::make_shared<CommonOptions>();
  auto plan_cells = std::make_shared<int>(11000);
  auto* plan = mems_app.add_subcommand("plan", "shortest sensorless orienting plan (Goldberg), squeeze-function plot");
  add_common(*plan, *plan_options);
  plan->add_option("--cells", *plan_cells, "array size for the broadcast budget");
  plan->callback([=] { run_plan(*plan_options, *shared_lookup, *plan_cells); });

  auto simulate_options = std::make_shared<CommonOptions>();
  auto simulate_cells = std::make_shared<int>(11000);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto trials = std::make_shared<int>(8);
  auto angles = std::make_shared<std::vector<double>>();
  auto* simulate = mems_app.add_subcommand("simulate", "run the plan on a discrete actuator array from random starts");
  add_common(*simulate, *simulate_options);
  simulate->add_option("--cells", *simulate_cells, "number of actuators (180 x 240 um, 10 uN)")
      ->check(CLI::Range(16, 2000000));
  simulate->add_option("--seed", *seed, "seed of the random starts");
  simulate->add_option("--trials", *trials, "number of random starts")->check(CLI::Range(1, 10000));
  simulate->add_option("--angles", *angles, "run these squeeze angles (rad, world frame) instead of the planned ones")
      ->delimiter(',');
  simulate->callback(
      [=] { run_simulate(*simulate_options, *shared_lookup, *simulate_cells, *seed, *trials, *angles); });

  auto sort_options = std::make_shared<CommonOptions>();
  auto gate = std::make_shared<double>(1e-4);
  auto bound = std::make_shared<int>(0);
  auto grid = std::make_shared<int>(0);
  auto* sort = mems_app.add_subcommand("sort", "find a squeeze program after which a fixed gate separates the parts");
  add_common(*sort, *sort_options);
  sort->add_option("--gate-tolerance", *gate, "smallest gap between width intervals (m)");
  sort->add_option("--max-length", *bound, "longest program to search (0: the plan-length bound, at most 4)");
  sort->add_option("--grid", *grid, "search later squeezes on a grid of N angles instead (the old method; 0: exact)")
      ->check(CLI::Range(0, 3600));
  sort->callback([=] { run_sort(*sort_options, *shared_lookup, *gate, *bound, *grid); });
}

}  // namespace iinv::mems
