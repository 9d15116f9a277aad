// Search for a squeeze program that lets a gate separate parts (sorting.hpp).
#include "sorting.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gripper.hpp"
#include "planner.hpp"

namespace iinv::mems {
namespace {

constexpr double pi = std::numbers::pi;

struct PartModel {
  std::string name;
  SqueezeFunction function;
  std::vector<Point> hull;
};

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

SortingResult find_sorting_program(const std::vector<std::pair<std::string, Polygon>>& parts, double gate_tolerance,
                                   std::size_t length_bound, int angle_steps, double slack) {
  SortingResult result;
  std::vector<PartModel> models;
  std::size_t bound = 1;
  for (const auto& [name, polygon] : parts) {
    const DeviceAnalysis analysis = analyse(polygon, Device::squeeze_field);
    if (!analysis.squeeze_function) {
      result.reason = name + ": " + analysis.error;
      return result;
    }
    bound = std::max(bound, plan_orientation(*analysis.squeeze_function, slack).length_bound);
    models.push_back({name, *analysis.squeeze_function, convex_hull(polygon.vertices())});
  }
  result.length_bound = length_bound > 0 ? length_bound : std::min<std::size_t>(bound, 4);
  if (models.size() < 2) {
    result.reason = "sorting needs at least two parts";
    return result;
  }
  angle_steps = std::max(angle_steps, 1);
  for (std::size_t length = 1; length <= result.length_bound; ++length) {
    const std::size_t later = length - 1;
    std::size_t combinations = 1;
    for (std::size_t i = 0; i < later; ++i) combinations *= static_cast<std::size_t>(angle_steps);
    for (std::size_t code = 0; code < combinations; ++code) {
      std::vector<double> angles{0.0};
      for (std::size_t i = 0, rest = code; i < later; ++i, rest /= static_cast<std::size_t>(angle_steps))
        angles.push_back(pi * static_cast<double>(rest % static_cast<std::size_t>(angle_steps)) / angle_steps);
      ++result.programs_tried;
      std::vector<GateInterval> intervals;
      for (const PartModel& model : models) {
        std::vector<double> orientations{0.0};
        // The first squeeze from an unknown orientation leaves exactly the stable angles.
        orientations.clear();
        for (std::size_t k = 0; k < model.function.count(); ++k)
          orientations.push_back(angles[0] - model.function.stable(static_cast<long>(k)));
        for (std::size_t i = 1; i < angles.size(); ++i) orientations = squeeze_set(model.function, orientations, angles[i], slack);
        GateInterval interval{model.name, INFINITY, -INFINITY};
        for (double phi : orientations) {
          const double width = diameter(model.hull, angles.back() - phi);
          interval.narrowest = std::min(interval.narrowest, width);
          interval.widest = std::max(interval.widest, width);
        }
        intervals.push_back(interval);
      }
      std::sort(intervals.begin(), intervals.end(),
                [](const GateInterval& a, const GateInterval& b) { return a.narrowest < b.narrowest; });
      bool separated = true;
      for (std::size_t i = 0; i + 1 < intervals.size() && separated; ++i)
        separated = intervals[i + 1].narrowest - intervals[i].widest >= gate_tolerance;
      if (!separated) continue;
      result.found = true;
      result.line_angles = angles;
      result.intervals = intervals;
      for (std::size_t i = 0; i + 1 < intervals.size(); ++i)
        result.gate_widths.push_back(0.5 * (intervals[i].widest + intervals[i + 1].narrowest));
      return result;
    }
  }
  result.reason = "no program of at most " + std::to_string(result.length_bound) +
                  " squeezes separates the parts by the gate tolerance";
  return result;
}

}  // namespace iinv::mems
