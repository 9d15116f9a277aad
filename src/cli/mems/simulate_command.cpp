// `iinv mems simulate`: a part's plan run on the discrete actuator array from random starts, against the
// array's own angular error (docs/mems.md).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/mems/mems_figures.hpp"
#include "cli/mems/part_options.hpp"
#include "mems/array_error.hpp"
#include "mems/array_slack.hpp"
#include "mems/plan_trials.hpp"
#include "mems/planner.hpp"

namespace iinv::cli {

namespace {

struct SimulateOptions {
  int cells = 11000;
  std::uint64_t seed = 1;
  int trials = 8;
  std::vector<double> angles;  // --angles: a given program instead of the planned one
};

int run_simulate(const CommonOptions& o, const PartOptions& options, const PartLookup& lookup,
                 const SimulateOptions& simulate) {
  const auto parts = load_parts(options, lookup);
  if (!parts) return 2;
  const auto& [name, part] = parts->front();
  const mems::ArrayGeometry array = mems::array_with_cells(simulate.cells);
  // Agreement within the array's derived angular error for this part (array_slack.hpp, docs/mems.md); the plan's
  // slack defaults to the same, so that each squeeze is robust to the array's discretisation.
  const double tolerance = mems::array_angle_error(array, part, mems::analyse(part, mems::Device::squeeze_field)).angle;
  mems::Plan plan =
      mems::plan_orientation(part, mems::Device::squeeze_field, options.slack > 0 ? options.slack : tolerance);
  // --angles runs a given program instead, e.g. one found on the array's own rests (docs/mems.md, "Ratchet outliers").
  for (double a : simulate.angles) {
    if (!std::isfinite(a)) {
      std::cerr << "--angles: every squeeze angle must be a finite number of radians\n";
      return 2;
    }
  }
  if (!simulate.angles.empty() && plan.period > 0.0) {
    plan.line_angles = simulate.angles;
    plan.exists = true;
  }
  if (!plan.exists) {
    std::cerr << name << ": " << plan.reason << "\n";
    return 1;
  }
  if (2 * part.radius() > std::min(array.columns * array.cell_width, array.rows * array.cell_height)) {
    std::cerr << name << ": the part does not fit on an array of " << simulate.cells << " cells\n";
    return 2;
  }
  const mems::PlanTrials runs = mems::run_plan_trials(array, part, plan, simulate.seed, simulate.trials);
  // The array's wrench against the continuous field's at every step, and the worst-case bound (array_error.hpp).
  const mems::ArrayErrorBound error_bound = mems::array_error_bound(array, part);
  // Unsettled runs are counted, not failed: the settle test (actuator_array.hpp) also flags parts that rest on the
  // array beyond the continuous potential's inflection, which a weakly stiff part such as the ratchet can do.
  const bool agree = runs.spread <= tolerance;
  const bool within_bound =
      runs.largest_moment_error <= error_bound.moment && runs.largest_force_error <= error_bound.force;
  if (!text_format(o)) {
    nlohmann::json trials = nlohmann::json::array();
    for (const mems::PlanTrial& run : runs.trials)
      trials.push_back(
          {{"start_rad", run.poses.front().angle}, {"final_rad", run.final_angle}, {"settled", run.settled}});
    const nlohmann::json discretisation{{"moment_bound_Nm", error_bound.moment},
                                        {"force_bound_N", error_bound.force},
                                        {"moment_scale_Nm", error_bound.moment_scale},
                                        {"relative_bound", error_bound.relative},
                                        {"boundary_cells", error_bound.boundary_cells},
                                        {"line_cells", error_bound.line_cells},
                                        {"largest_moment_error_Nm", runs.largest_moment_error},
                                        {"largest_force_error_N", runs.largest_force_error},
                                        {"within_bound", within_bound}};
    std::cout << nlohmann::json{{"part", name},
                                {"cells", array.cell_count()},
                                {"plan_rad", plan.line_angles},
                                {"plan_source", simulate.angles.empty() ? "planner" : "--angles"},
                                {"runs", trials},
                                {"spread_rad", runs.spread},
                                {"tolerance_rad", tolerance},
                                {"unsettled_runs", runs.unsettled},
                                {"agree", agree},
                                {"discretisation", discretisation}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << name << " on " << array.cell_count() << " cells (" << array.rows << " x " << array.columns
              << "), plan of " << plan.length() << " squeezes, " << simulate.trials
              << " random starts: final orientations spread " << runs.spread << " rad (tolerance " << tolerance << "), "
              << runs.unsettled
              << " runs not settled by the time limit: " << (agree ? "one orientation" : "NOT one orientation") << "\n";
    std::cout << "  discretisation: |M_array - M_continuous| <= " << error_bound.moment << " N m ("
              << error_bound.relative << " of the largest continuous moment " << error_bound.moment_scale
              << " N m), measured at most " << runs.largest_moment_error << " N m; |F| error <= " << error_bound.force
              << " N, measured " << runs.largest_force_error << " N" << (within_bound ? "" : ": BOUND VIOLATED")
              << "\n";
  }
  if (!o.output.empty() && !write_picture(plan_trials_figure(array, part, plan, runs), o.output)) return 2;
  return agree && within_bound ? 0 : 1;
}

}  // namespace

Action register_mems_simulate(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup) {
  auto options = std::make_shared<PartOptions>();
  auto simulate = std::make_shared<SimulateOptions>();
  CLI::App* cmd = mems_app.add_subcommand("simulate", "run the plan on a discrete actuator array from random starts");
  add_part_options(*cmd, o, *options);
  cmd->add_option("--cells", simulate->cells, "number of actuators (180 x 240 um, 10 uN)")
      ->check(CLI::Range(16, 2000000));
  cmd->add_option("--seed", simulate->seed, "seed of the random starts");
  cmd->add_option("--trials", simulate->trials, "number of random starts")->check(CLI::Range(1, 10000));
  cmd->add_option("--angles", simulate->angles,
                  "run these squeeze angles (rad, world frame) instead of the planned ones")
      ->delimiter(',');
  return [&o, options, simulate, lookup] { return run_simulate(o, *options, lookup, *simulate); };
}

}  // namespace iinv::cli
