// The sorting searches' shared pieces and the grid search, the baseline (sorting.hpp). The exact search is in
// sorting_exact.cpp.
#include "sorting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gripper.hpp"
#include "planner.hpp"
#include "sorting_parts.hpp"

namespace iinv::mems {
namespace sorting_detail {

std::optional<std::vector<PartModel>> build_models(const std::vector<std::pair<std::string, Polygon>>& parts,
                                                   std::size_t length_bound, double slack, SortingResult& result) {
  std::vector<PartModel> models;
  std::size_t bound = 1;
  for (const auto& [name, polygon] : parts) {
    const DeviceAnalysis analysis = analyse(polygon, Device::squeeze_field);
    if (!analysis.squeeze_function) {
      result.reason = name + ": " + analysis.error;
      return std::nullopt;
    }
    bound = std::max(bound, plan_orientation(*analysis.squeeze_function, slack).length_bound);
    models.push_back({name, *analysis.squeeze_function, convex_hull(polygon.vertices())});
  }
  result.length_bound = length_bound > 0 ? length_bound : std::min<std::size_t>(bound, 4);
  if (models.size() < 2) {
    result.reason = "sorting needs at least two parts";
    return std::nullopt;
  }
  return models;
}

GateOutcome gate_outcome(const std::vector<PartModel>& models, const std::vector<std::vector<double>>& stable_angles) {
  GateOutcome outcome;
  for (std::size_t p = 0; p < models.size(); ++p) {
    GateInterval interval{models[p].name, std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    for (double s : stable_angles[p]) {
      const double width = diameter(models[p].hull, s);
      interval.narrowest = std::min(interval.narrowest, width);
      interval.widest = std::max(interval.widest, width);
    }
    outcome.intervals.push_back(interval);
  }
  std::sort(outcome.intervals.begin(), outcome.intervals.end(),
            [](const GateInterval& a, const GateInterval& b) { return a.narrowest < b.narrowest; });
  outcome.gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < outcome.intervals.size(); ++i)
    outcome.gap = std::min(outcome.gap, outcome.intervals[i + 1].narrowest - outcome.intervals[i].widest);
  return outcome;
}

void record_program(const std::vector<double>& angles, const GateOutcome& outcome, SortingResult& result) {
  result.found = true;
  result.line_angles = angles;
  result.intervals = outcome.intervals;
  result.separation = outcome.gap;
  result.gate_widths.clear();
  for (std::size_t i = 0; i + 1 < outcome.intervals.size(); ++i)
    result.gate_widths.push_back(0.5 * (outcome.intervals[i].widest + outcome.intervals[i + 1].narrowest));
}

}  // namespace sorting_detail

namespace {

constexpr double pi = std::numbers::pi;
using sorting_detail::PartModel;

// World orientations after one squeeze at alpha; a start within `slack` of an unstable angle may go either way.
std::vector<double> squeeze_set(const SqueezeFunction& function, const std::vector<double>& orientations, double alpha,
                                double slack) {
  std::vector<double> result;
  for (double phi : orientations) {
    const double theta = alpha - phi;
    for (double probe : {theta - slack, theta + slack}) result.push_back(alpha - function.apply(probe));
  }
  for (double& phi : result) {
    phi = std::fmod(phi, function.period());
    if (phi < 0.0) phi += function.period();
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
               result.end());
  return result;
}

}  // namespace

SortingResult find_sorting_program_grid(const std::vector<std::pair<std::string, Polygon>>& parts,
                                        double gate_tolerance, std::size_t length_bound, int angle_steps,
                                        double slack) {
  SortingResult result;
  const auto models = sorting_detail::build_models(parts, length_bound, slack, result);
  if (!models) return result;
  angle_steps = std::max(angle_steps, 1);
  const auto steps = static_cast<std::size_t>(angle_steps);
  for (std::size_t length = 1; length <= result.length_bound; ++length) {
    std::size_t combinations = 1;
    for (std::size_t i = 1; i < length; ++i) combinations *= steps;
    for (std::size_t code = 0; code < combinations; ++code) {
      std::vector<double> angles{0.0};
      for (std::size_t i = 1, rest = code; i < length; ++i, rest /= steps)
        angles.push_back(pi * static_cast<double>(rest % steps) / angle_steps);
      ++result.programs_tried;
      std::vector<std::vector<double>> stable_angles;
      for (const PartModel& model : *models) {
        // The first squeeze from an unknown orientation leaves exactly the stable angles.
        std::vector<double> orientations;
        for (std::size_t k = 0; k < model.function.count(); ++k)
          orientations.push_back(angles[0] - model.function.stable(static_cast<long>(k)));
        for (std::size_t i = 1; i < angles.size(); ++i)
          orientations = squeeze_set(model.function, orientations, angles[i], slack);
        std::vector<double> relative;
        for (double phi : orientations) relative.push_back(angles.back() - phi);
        stable_angles.push_back(relative);
      }
      const auto outcome = sorting_detail::gate_outcome(*models, stable_angles);
      if (outcome.gap < gate_tolerance) continue;
      sorting_detail::record_program(angles, outcome, result);
      return result;
    }
  }
  result.reason = "no program of at most " + std::to_string(result.length_bound) + " squeezes on the grid of " +
                  std::to_string(angle_steps) + " angles separates the parts by the gate tolerance";
  return result;
}

}  // namespace iinv::mems
