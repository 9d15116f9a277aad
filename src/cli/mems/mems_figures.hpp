#pragma once
/// The pictures of `iinv mems ...` (-o FILE.svg|png, through src/plot): potentials with their equilibria,
/// squeeze functions, a plan's runs on the array, the width intervals a sorting gate separates.
#include <string>

#include "mems/actuator_array.hpp"
#include "mems/equilibria.hpp"
#include "mems/plan_trials.hpp"
#include "mems/sorting.hpp"
#include "plot/plot.hpp"

namespace iinv::cli {

void potential_panel(plot::Figure& figure, const mems::DeviceAnalysis& analysis, const std::string& title);
void squeeze_function_panel(plot::Figure& figure, const mems::SqueezeFunction& function);
/// One panel per step: every run's outline at the start and after each squeeze, the squeeze lines dashed.
plot::Figure plan_trials_figure(const mems::ArrayGeometry& array, const mems::Polygon& part, const mems::Plan& plan,
                                const mems::PlanTrials& runs);
/// Each part's interval of widths across the last line, one row per part, with the slots between them.
plot::Figure sorting_figure(const mems::SortingResult& result);

/// Writes `figure` to `path` (nothing when empty); false after printing why.
bool write_picture(const plot::Figure& figure, const std::string& path);

}  // namespace iinv::cli
