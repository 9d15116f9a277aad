// Root finding for equilibria, symmetry period and the squeeze function (equilibria.hpp).
#include "equilibria.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "gripper.hpp"
#include "bisector_sweep.hpp"
#include "squeeze_field.hpp"

namespace iinv::mems {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double angle_precision = 1e-13;

double wrap_to_pi(double angle) {
  double wrapped = std::fmod(angle, pi);
  if (wrapped < 0.0) wrapped += pi;
  if (wrapped >= pi) wrapped -= pi;
  return wrapped;
}

// Bisection on a bracket [low, high] where slope(low) and slope(high) have opposite signs.
double refine_root(const std::function<double(double)>& slope, double low, double high, double slope_low) {
  for (int iteration = 0; iteration < 200 && high - low > angle_precision; ++iteration) {
    const double middle = 0.5 * (low + high);
    const double value = slope(middle);
    if (value == 0.0) return middle;
    if ((value < 0.0) == (slope_low < 0.0)) {
      low = middle;
      slope_low = value;
    } else {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

// Golden-section search for the minimum of sign * slope on [low, high].
double extremum(const std::function<double(double)>& slope, double sign, double low, double high) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = low, b = high;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = sign * slope(x1), f2 = sign * slope(x2);
  for (int iteration = 0; iteration < 80 && b - a > 1e-12; ++iteration) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = sign * slope(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = sign * slope(x2);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

const char* device_name(Device device) { return device == Device::gripper ? "gripper" : "squeeze"; }

OrientationModel squeeze_field_model(const Polygon& part) {
  auto shared = std::make_shared<const Polygon>(part);
  OrientationModel model;
  model.device = Device::squeeze_field;
  model.potential = [shared](double theta) { return squeeze_state(*shared, theta).potential; };
  model.slope = [shared](double theta) { return squeeze_state(*shared, theta).moment; };
  model.vertex_count = part.size();
  return model;
}

OrientationModel gripper_model(const Polygon& part) {
  auto hull = std::make_shared<const std::vector<Point>>(convex_hull(part.vertices()));
  OrientationModel model;
  model.device = Device::gripper;
  model.potential = [hull](double theta) { return diameter(*hull, theta); };
  model.slope = [hull](double theta) { return diameter_slope(*hull, theta); };
  model.vertex_count = hull->size();
  return model;
}

OrientationModel orientation_model(const Polygon& part, Device device) {
  return device == Device::gripper ? gripper_model(part) : squeeze_field_model(part);
}

namespace {

// The slope sampled at theta[0] = 0 < ... < theta[count] = pi (slope[count] repeats slope[0]: period pi), with a
// function that evaluates the slope inside interval i = [theta[i], theta[i + 1]] for refinement.
struct SlopeSamples {
  std::vector<double> theta;
  std::vector<double> slope;
  std::function<double(std::size_t, double)> slope_in;
};

// Every sign change refined by bisection to 1e-13 rad; exact zeros classified by their neighbours; dips of |slope|
// toward zero without a sign change searched (golden section) for a hidden pair of roots.
std::vector<Equilibrium> roots_from_samples(const SlopeSamples& samples, const std::function<double(double)>& potential) {
  const std::size_t count = samples.theta.size() - 1;
  const auto& slopes = samples.slope;
  double largest = 0.0;
  for (double value : slopes) largest = std::max(largest, std::abs(value));
  // Slopes below this are treated as zero when deciding whether a dip hides two roots.
  const double negligible = 1e-12 * largest;
  std::vector<std::pair<double, bool>> roots;  // angle, stable
  for (std::size_t i = 0; i < count; ++i) {
    const std::function<double(double)> slope = [&, i](double theta) { return samples.slope_in(i, theta); };
    auto add_root = [&](double low, double high, double slope_low) {
      double angle = wrap_to_pi(refine_root(slope, low, high, slope_low));
      if (angle > pi - 1e-11) angle = 0.0;  // the same angle as 0 on the circle of line directions
      roots.emplace_back(angle, slope_low < 0.0);  // slope - then + : a minimum
    };
    const double low = samples.theta[i], high = samples.theta[i + 1];
    const double slope_low = slopes[i], slope_high = slopes[i + 1];
    if (slope_low == 0.0) {
      // Classify an exact zero by its neighbours.
      const double before = slopes[(i + count - 1) % count], after = slope_high;
      if (before < 0.0 && after > 0.0) roots.emplace_back(low, true);
      if (before > 0.0 && after < 0.0) roots.emplace_back(low, false);
      continue;
    }
    if (slope_high == 0.0) continue;  // handled as the next sample's exact zero
    if ((slope_low < 0.0) != (slope_high < 0.0)) {
      add_root(low, high, slope_low);
      continue;
    }
    if (high <= low) continue;
    // No sign change: a dip of |slope| toward zero around this interval may hide two roots.
    const double before = slopes[(i + count - 1) % count];
    const double after = slopes[(i + 2) % count];
    const double sign = slope_low > 0.0 ? 1.0 : -1.0;
    const bool dipping = sign * slope_low < sign * before || sign * slope_high < sign * after;
    if (!dipping) continue;
    // Only a dip whose parabola through three samples comes within reach of zero can hide two roots; the margin of
    // 4x the parabola's depth keeps kinks and sharp curvature in (they bend faster than a parabola predicts).
    const double a = sign * before, b = sign * slope_low, c = sign * slope_high, d = sign * after;
    const double depth = std::max(std::max(0.0, a - b), std::max(0.0, d - c)) + std::abs(b - c);
    if (std::min(b, c) > 4.0 * depth) continue;
    const double at = extremum(slope, sign, low, high);
    const double value = slope(at);
    if (sign * value < -negligible) {
      add_root(low, at, slope_low);
      add_root(at, high, value);
    }
  }
  std::sort(roots.begin(), roots.end());
  std::vector<Equilibrium> equilibria;
  for (const auto& [angle, stable] : roots) {
    if (!equilibria.empty() && std::abs(angle - equilibria.back().angle) < 1e-11) continue;
    equilibria.push_back({angle, stable, potential(angle)});
  }
  if (equilibria.size() >= 2 && equilibria.front().angle + pi - equilibria.back().angle < 1e-11)
    equilibria.pop_back();
  return equilibria;
}

}  // namespace

std::vector<Equilibrium> find_equilibria(const OrientationModel& model, std::size_t samples) {
  if (samples == 0) samples = std::max<std::size_t>(2048, 8 * model.vertex_count);
  const double step = pi / static_cast<double>(samples);
  SlopeSamples sampled;
  for (std::size_t i = 0; i < samples; ++i) {
    sampled.theta.push_back(step * static_cast<double>(i));
    sampled.slope.push_back(model.slope(sampled.theta.back()));
  }
  sampled.theta.push_back(pi);
  sampled.slope.push_back(sampled.slope.front());  // the potential has period pi
  sampled.slope_in = [&model](std::size_t, double theta) { return model.slope(theta); };
  return roots_from_samples(sampled, model.potential);
}

std::vector<Equilibrium> find_squeeze_equilibria(const Polygon& part) {
  const BisectorSweep sweep = sweep_bisector(part);
  if (!sweep.complete) return find_equilibria(squeeze_field_model(part));
  SlopeSamples sampled;
  for (const auto& sample : sweep.samples) {
    sampled.theta.push_back(sample.theta);
    sampled.slope.push_back(sample.moment);
  }
  // Interval i lies inside the piece of its right-hand sample (bisector_sweep.hpp); the general sweep of
  // squeeze_state is the fallback should the closed form not converge.
  sampled.slope_in = [&sweep, &part](std::size_t i, double theta) {
    const auto& right = sweep.samples[i + 1];
    const BisectorPiece::Value value = sweep.pieces[right.piece].evaluate(theta, sweep.samples[i].offset);
    return value.converged ? value.moment : squeeze_state(part, theta).moment;
  };
  return roots_from_samples(sampled, [&part](double theta) { return squeeze_state(part, theta).potential; });
}

double symmetry_period(const OrientationModel& model, const std::vector<Equilibrium>& equilibria) {
  const long stable_count = std::count_if(equilibria.begin(), equilibria.end(), [](const Equilibrium& e) { return e.stable; });
  if (stable_count == 0) return pi;
  double scale = 0.0;
  constexpr int probes = 97;
  std::vector<double> probe_values(probes);
  for (int i = 0; i < probes; ++i) {
    probe_values[i] = model.potential(pi * (i + 0.37) / probes);
    scale = std::max(scale, std::abs(probe_values[i]));
  }
  for (long k = stable_count; k >= 2; --k) {
    if (stable_count % k != 0) continue;
    const double period = pi / static_cast<double>(k);
    bool matches = true;
    for (int i = 0; i < probes && matches; ++i)
      matches = std::abs(model.potential(pi * (i + 0.37) / probes + period) - probe_values[i]) <= 1e-9 * scale;
    for (const Equilibrium& e : equilibria) {
      if (!matches) break;
      const double shifted = wrap_to_pi(e.angle + period);
      matches = std::any_of(equilibria.begin(), equilibria.end(), [&](const Equilibrium& other) {
        const double gap = std::abs(other.angle - shifted);
        return other.stable == e.stable && std::min(gap, pi - gap) < 1e-7;
      });
    }
    if (matches) return period;
  }
  return pi;
}

std::optional<SqueezeFunction> SqueezeFunction::build(const std::vector<Equilibrium>& equilibria, double period,
                                                      std::string& error) {
  // Reduce modulo the period (the equilibria repeat with it) and merge copies, including one just below the
  // period that is the same angle as 0.
  std::vector<Equilibrium> in_period;
  for (Equilibrium e : equilibria) {
    e.angle = std::fmod(e.angle, period);
    if (e.angle > period - 1e-9) e.angle -= period;
    if (e.angle < 0.0 && e.angle > -1e-9) e.angle = 0.0;
    in_period.push_back(e);
  }
  std::sort(in_period.begin(), in_period.end(),
            [](const Equilibrium& x, const Equilibrium& y) { return x.angle < y.angle; });
  std::vector<Equilibrium> merged;
  for (const Equilibrium& e : in_period)
    if (merged.empty() || e.angle - merged.back().angle > 1e-9) merged.push_back(e);
  if (merged.size() >= 2 && merged.front().angle + period - merged.back().angle <= 1e-9) merged.pop_back();
  in_period = merged;
  const std::size_t stable_count = static_cast<std::size_t>(
      std::count_if(in_period.begin(), in_period.end(), [](const Equilibrium& e) { return e.stable; }));
  if (stable_count == 0 || in_period.size() != 2 * stable_count) {
    error = "the equilibria do not alternate between stable and unstable (" + std::to_string(stable_count) +
            " stable of " + std::to_string(in_period.size()) + " in one period); the potential may be degenerate";
    return std::nullopt;
  }
  // Rotate so the list starts with an unstable angle; if the first is stable, its left boundary is the last
  // unstable angle one period earlier.
  std::size_t first_unstable = 0;
  while (in_period[first_unstable].stable) ++first_unstable;
  SqueezeFunction function;
  function.period_ = period;
  for (std::size_t i = 0; i < in_period.size(); ++i) {
    const std::size_t index = (first_unstable + i) % in_period.size();
    const double lift = first_unstable + i >= in_period.size() ? period : 0.0;
    const double angle = in_period[index].angle + lift;
    const bool expected_stable = i % 2 == 1;
    if (in_period[index].stable != expected_stable) {
      error = "two neighbouring equilibria have the same stability; the potential may be degenerate";
      return std::nullopt;
    }
    (expected_stable ? function.stable_ : function.unstable_).push_back(angle);
  }
  // Keep the lift starting near zero: shift by one period if the first unstable angle is past it.
  if (function.unstable_.front() > 0.0 && function.stable_.back() > period) {
    // Fine as is: basin indexing handles any lift.
  }
  return function;
}

double SqueezeFunction::stable(long k) const {
  const long n = static_cast<long>(stable_.size());
  const long wraps = (k >= 0 ? k / n : -((-k + n - 1) / n));
  return stable_[static_cast<std::size_t>(k - wraps * n)] + static_cast<double>(wraps) * period_;
}

double SqueezeFunction::unstable(long k) const {
  const long n = static_cast<long>(unstable_.size());
  const long wraps = (k >= 0 ? k / n : -((-k + n - 1) / n));
  return unstable_[static_cast<std::size_t>(k - wraps * n)] + static_cast<double>(wraps) * period_;
}

long SqueezeFunction::basin_of(double theta) const {
  const long n = static_cast<long>(stable_.size());
  const double base = unstable_.front();
  const long wraps = static_cast<long>(std::floor((theta - base) / period_));
  const double reduced = theta - static_cast<double>(wraps) * period_;
  const auto it = std::upper_bound(unstable_.begin(), unstable_.end(), reduced);
  const long index = static_cast<long>(it - unstable_.begin()) - 1;
  return std::clamp(index, 0L, n - 1) + wraps * n;
}

DeviceAnalysis analyse(const Polygon& part, Device device) {
  DeviceAnalysis analysis;
  analysis.model = orientation_model(part, device);
  analysis.equilibria =
      device == Device::squeeze_field ? find_squeeze_equilibria(part) : find_equilibria(analysis.model);
  analysis.period = symmetry_period(analysis.model, analysis.equilibria);
  analysis.squeeze_function = SqueezeFunction::build(analysis.equilibria, analysis.period, analysis.error);
  return analysis;
}

}  // namespace iinv::mems
