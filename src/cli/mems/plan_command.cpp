// `iinv mems plan`: every part's shortest sensorless orienting plan (Goldberg) and its broadcast budget.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/mems/mems_figures.hpp"
#include "cli/mems/part_options.hpp"
#include "mems/actuator_array.hpp"
#include "mems/planner.hpp"

namespace iinv::cli {

namespace {

int run_plan(const CommonOptions& o, const PartOptions& options, const PartLookup& lookup, int cells) {
  const auto parts = load_parts(options, lookup);
  if (!parts) return 2;
  const mems::Device device = device_of(options);
  int code = 0;
  nlohmann::json out = nlohmann::json::array();
  plot::Figure figure;
  figure.columns = 2;
  for (const auto& [name, part] : *parts) {
    const mems::DeviceAnalysis analysis = mems::analyse(part, device);
    mems::Plan plan;
    if (analysis.squeeze_function) {
      plan = mems::plan_orientation(*analysis.squeeze_function,
                                    options.slack > 0 ? std::optional(options.slack) : std::nullopt);
      squeeze_function_panel(figure, *analysis.squeeze_function);
    } else {
      plan.reason = "no finite plan: " + analysis.error;
    }
    potential_panel(figure, analysis, name + ": potential");
    const mems::BroadcastBudget budget =
        mems::broadcast_budget(mems::array_with_cells(cells), static_cast<std::int64_t>(plan.length()), plan.slack);
    nlohmann::json entry{{"part", name},
                         {"device", mems::device_name(device)},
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
    if (text_format(o)) {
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
  if (!text_format(o)) std::cout << out.dump(2) << "\n";
  if (!write_picture(figure, o.output)) return 2;
  return code;
}

}  // namespace

Action register_mems_plan(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup) {
  auto options = std::make_shared<PartOptions>();
  auto cells = std::make_shared<int>(11000);
  CLI::App* cmd =
      mems_app.add_subcommand("plan", "shortest sensorless orienting plan (Goldberg), squeeze-function plot");
  add_part_options(*cmd, o, *options);
  cmd->add_option("--cells", *cells, "array size for the broadcast budget");
  return [&o, options, cells, lookup] { return run_plan(o, *options, lookup, *cells); };
}

}  // namespace iinv::cli
