// Goldberg's back-chaining planner and its brute-force check (planner.hpp).
#include "planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace iinv::mems {
namespace {

constexpr double pi = std::numbers::pi;

double wrap(double angle, double period) {
  double wrapped = std::fmod(angle, period);
  if (wrapped < 0.0) wrapped += period;
  if (wrapped >= period) wrapped -= period;
  return wrapped;
}

struct Level {
  double width;  // intervals narrower than this are handled by the squeezes of this level and below
  long first;    // basins first..last
  long last;
};

}  // namespace

Plan plan_orientation(const SqueezeFunction& function, std::optional<double> slack_option) {
  Plan plan;
  plan.period = function.period();
  plan.stable_count = function.count();
  plan.length_bound = plan.stable_count * plan.stable_count + 1;
  plan.linear_bound = plan.stable_count;
  plan.slack = slack_option.value_or(1e-3 * function.period());
  const long n = static_cast<long>(function.count());
  const double slack = plan.slack;

  // The first squeeze leaves the stable angles; they span the period minus the widest gap between them.
  long gap_start = 0;
  double widest_gap = -1.0;
  for (long k = 0; k < n; ++k) {
    const double gap = function.stable(k + 1) - function.stable(k);
    if (gap > widest_gap) {
      widest_gap = gap;
      gap_start = k;
    }
  }
  const double first_span = n == 1 ? 0.0 : function.period() - widest_gap;

  std::vector<Level> levels;
  if (n > 1) {
    Level best{-1.0, 0, 0};
    for (long k = 0; k < n; ++k) {
      const double width = function.unstable(k + 1) - function.unstable(k) - 2.0 * slack;
      if (width > best.width) best = {width, k, k};
    }
    levels.push_back(best);
    while (levels.back().width <= first_span) {
      const double limit = levels.back().width;
      Level next{-1.0, 0, 0};
      for (long first = 0; first < n; ++first) {
        for (long last = first; last < first + n; ++last) {
          if (function.stable(last) - function.stable(first) >= limit) break;
          const double width = function.unstable(last + 1) - function.unstable(first) - 2.0 * slack;
          if (width > next.width) next = {width, first, last};
        }
      }
      if (next.width <= limit || levels.size() > plan.length_bound) {
        plan.reason = "no finite plan: no union of basins wider than " + std::to_string(limit) +
                      " rad maps into a narrower interval (slack " + std::to_string(slack) + " rad)";
        return plan;
      }
      levels.push_back(next);
    }
  }

  // Forward pass: track the interval [low, high] of possible world orientations.
  double alpha = 0.0;
  plan.line_angles.push_back(0.0);
  double low = alpha - function.stable(gap_start) - function.period();
  double high = alpha - function.stable(gap_start + 1);
  if (n == 1) low = high = alpha - function.stable(0);
  for (auto level = levels.rbegin(); level != levels.rend(); ++level) {
    // Centre the relative interval [alpha - high, alpha - low] in the union of basins first..last.
    alpha = 0.5 * (low + high) + 0.5 * (function.unstable(level->first) + function.unstable(level->last + 1));
    plan.line_angles.push_back(wrap(alpha, pi));
    const double new_low = alpha - function.stable(level->last);
    const double new_high = alpha - function.stable(level->first);
    low = new_low;
    high = new_high;
  }
  plan.exists = true;
  plan.final_orientation = wrap(0.5 * (low + high), function.period());
  return plan;
}

Plan plan_orientation(const Polygon& part, Device device, std::optional<double> slack) {
  const DeviceAnalysis analysis = analyse(part, device);
  if (!analysis.squeeze_function) {
    Plan plan;
    plan.period = analysis.period;
    plan.reason = "no finite plan: " + analysis.error;
    return plan;
  }
  return plan_orientation(*analysis.squeeze_function, slack);
}

double integrate_squeeze(const OrientationModel& model, double alpha, double phi) {
  // Gradient flow d(theta)/dt = -U'(theta), theta = alpha - phi, by explicit steps with step halving: the step is
  // limited so theta never moves more than 0.01 rad, and the flow stops when a step moves less than 1e-12 rad.
  double theta = alpha - phi;
  double scale = 0.0;
  for (int i = 0; i < 16; ++i) scale = std::max(scale, std::abs(model.slope(pi * i / 16.0 + 0.05)));
  if (scale == 0.0) return phi;
  double rate = 0.01 / scale;
  for (int iteration = 0; iteration < 200000; ++iteration) {
    const double slope = model.slope(theta);
    double move = -rate * slope;
    move = std::clamp(move, -0.01, 0.01);
    const double next = theta + move;
    // Overshooting a minimum flips the slope: halve the rate so the flow settles instead of oscillating.
    if ((model.slope(next) > 0.0) != (slope > 0.0)) rate *= 0.5;
    theta = next;
    if (std::abs(move) < 1e-12) break;
  }
  return alpha - theta;
}

PlanCheck verify_plan_brute_force(const OrientationModel& model, const std::vector<double>& line_angles, double period,
                                  std::size_t starts, std::uint64_t seed, double tolerance) {
  PlanCheck check;
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, 2.0 * pi);
  for (std::size_t i = 0; i < 2 * starts; ++i) {
    // Evenly spaced starts are offset by an irrational fraction so none sits exactly on an unstable equilibrium
    // (a measure-zero set from which the frictionless model never moves).
    double phi = i < starts ? 2.0 * pi * (static_cast<double>(i) + 0.3183098861837907) / static_cast<double>(starts)
                            : uniform(generator);
    for (double alpha : line_angles) phi = integrate_squeeze(model, alpha, phi);
    check.finals.push_back(wrap(phi, period));
  }
  check.starts = check.finals.size();
  for (double a : check.finals) {
    const double gap = std::abs(a - check.finals.front());
    check.largest_spread = std::max(check.largest_spread, std::min(gap, period - gap));
  }
  check.all_agree = check.largest_spread <= tolerance;
  return check;
}

}  // namespace iinv::mems
