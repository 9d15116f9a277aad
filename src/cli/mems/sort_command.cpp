// `iinv mems sort`: a squeeze program after which a fixed gate separates the parts by their widths.
#include <algorithm>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/mems/mems_figures.hpp"
#include "cli/mems/part_options.hpp"
#include "mems/sorting.hpp"

namespace iinv::cli {

namespace {

struct SortOptions {
  double gate_tolerance = 1e-4;
  int max_length = 0;  // 0: the plan-length bound, at most 4
  int grid = 0;        // > 0: the old grid search (the baseline) instead of the exact one
};

int run_sort(const CommonOptions& o, const PartOptions& options, const PartLookup& lookup, const SortOptions& sort) {
  const auto parts = load_parts(options, lookup);
  if (!parts) return 2;
  if (parts->size() < 2) {
    std::cerr << "sort needs at least two parts (a --polygon file with \"parts\": [...], or several --part)\n";
    return 2;
  }
  const auto length = static_cast<std::size_t>(std::max(sort.max_length, 0));
  const int grid = sort.grid;
  const mems::SortingResult result = grid > 0
                                         ? mems::find_sorting_program_grid(*parts, sort.gate_tolerance, length, grid)
                                         : mems::find_sorting_program(*parts, sort.gate_tolerance, length);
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
  if (!text_format(o)) {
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
  if (!o.output.empty() && !write_picture(sorting_figure(result), o.output)) return 2;
  return result.found ? 0 : 1;
}

}  // namespace

Action register_mems_sort(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup) {
  auto options = std::make_shared<PartOptions>();
  auto sort = std::make_shared<SortOptions>();
  CLI::App* cmd =
      mems_app.add_subcommand("sort", "find a squeeze program after which a fixed gate separates the parts");
  add_part_options(*cmd, o, *options);
  cmd->add_option("--gate-tolerance", sort->gate_tolerance, "smallest gap between width intervals (m)");
  cmd->add_option("--max-length", sort->max_length, "longest program to search (0: the plan-length bound, at most 4)");
  cmd->add_option("--grid", sort->grid,
                  "search later squeezes on a grid of N angles instead (the old method; 0: exact)")
      ->check(CLI::Range(0, 3600));
  return [&o, options, sort, lookup] { return run_sort(o, *options, lookup, *sort); };
}

}  // namespace iinv::cli
