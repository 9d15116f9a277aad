// Root finding for equilibria, symmetry period and the squeeze function (equilibria.hpp).
#include "equilibria.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "bisector_sweep.hpp"
#include "gripper.hpp"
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
  // Only the sign of slope_low matters.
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
  // On the unit copy's hull, scaled back: the width is linear in the part's size.
  auto hull = std::make_shared<const std::vector<Point>>(convex_hull(part.unit_vertices()));
  const double size = part.radius();
  OrientationModel model;
  model.device = Device::gripper;
  model.potential = [hull, size](double theta) { return size * diameter(*hull, theta); };
  model.slope = [hull, size](double theta) { return size * diameter_slope(*hull, theta); };
  model.vertex_count = hull->size();
  return model;
}

OrientationModel orientation_model(const Polygon& part, Device device) {
  return device == Device::gripper ? gripper_model(part) : squeeze_field_model(part);
}

namespace {

int sign_of(double value, double zero) { return value > zero ? 1 : value < -zero ? -1 : 0; }

// Nodes on the circle of line angles [0, pi) (period pi: the node after the last is the first plus pi), with the
// slope's sign just left and just right of each node. At an ordinary node both are the sign of the slope there; at a
// node where the slope is zero to rounding they come from one-sided derivatives (or the neighbours), so an
// equilibrium sitting exactly on a node is found once and classified by how the slope leaves it.
struct CircleSamples {
  std::vector<double> theta;
  std::vector<double> slope;
  std::vector<int> left, right;
  std::function<double(std::size_t, double)> slope_in;  ///< the slope inside interval i = [theta[i], theta[i + 1]]
};

// Roots: at a node whose left and right signs differ, and by bisection to 1e-13 rad inside an interval whose ends'
// facing signs differ. Where |slope| dips toward zero inside an interval without a sign change, the dip's bottom is
// located (golden section) and, if it crosses zero by more than `zero`, gives a pair of roots.
std::vector<std::pair<double, bool>> circle_roots(const CircleSamples& samples, double zero) {
  const std::size_t count = samples.theta.size();
  std::vector<std::pair<double, bool>> roots;  // angle, stable
  const auto& slopes = samples.slope;
  for (std::size_t i = 0; i < count; ++i) {
    if (samples.left[i] != 0 && samples.right[i] != 0 && samples.left[i] != samples.right[i])
      roots.emplace_back(samples.theta[i], samples.right[i] > 0);
    const std::size_t j = (i + 1) % count;
    const double low = samples.theta[i], high = j == 0 ? pi : samples.theta[j];
    if (!(high > low)) continue;
    const std::function<double(double)> slope = [&, i](double theta) { return samples.slope_in(i, theta); };
    const int from = samples.right[i], to = samples.left[j];
    auto add_root = [&](double a, double b, int sign_a) {
      const double angle = wrap_to_pi(refine_root(slope, a, b, sign_a));
      roots.emplace_back(angle, sign_a < 0);  // slope - then + : a minimum
    };
    if (from != 0 && to != 0 && from != to) {
      add_root(low, high, from);
      continue;
    }
    if (from == 0 || from != to) continue;
    // No sign change: a dip of |slope| toward zero around this interval may hide two roots.
    const double sign = from;
    const double before = slopes[(i + count - 1) % count], after = slopes[(j + 1) % count];
    const double a = sign * before, b = sign * slopes[i], c = sign * slopes[j], d = sign * after;
    const bool dipping = b < a || c < d;
    if (!dipping) continue;
    // Only a dip whose parabola through three samples comes within reach of zero can hide two roots; the margin of
    // 4x the parabola's depth keeps kinks and sharp curvature in (they bend faster than a parabola predicts).
    const double depth = std::max(std::max(0.0, a - b), std::max(0.0, d - c)) + std::abs(b - c);
    if (std::min(b, c) > 4.0 * depth) continue;
    const double at = extremum(slope, sign, low, high);
    const double value = slope(at);
    if (sign * value < -zero) {
      add_root(low, at, from);
      add_root(at, high, -from);
    }
  }
  std::sort(roots.begin(), roots.end());
  // Roots closer than the bisection's precision are one (a root refined onto a node from both sides).
  std::vector<std::pair<double, bool>> unique;
  for (const auto& root : roots)
    if (unique.empty() || root.first - unique.back().first > 1e-12) unique.push_back(root);
  if (unique.size() >= 2 && unique.front().first + pi - unique.back().first <= 1e-12) unique.pop_back();
  return unique;
}

// Slopes below this (on the part's unit copy, where slopes are of order 1) are zero: rounding is ~1e-15 there. It is
// also the depth resolution: a pair of equilibria between which |slope| never exceeds it is one flat point.
constexpr double unit_slope_zero = 1e-12;

// Signs at a sample from its value alone (zero in the band: decided by the neighbours).
void signs_from_neighbours(CircleSamples& samples, double zero) {
  const std::size_t count = samples.theta.size();
  samples.left.assign(count, 0);
  samples.right.assign(count, 0);
  for (std::size_t i = 0; i < count; ++i) samples.left[i] = samples.right[i] = sign_of(samples.slope[i], zero);
  for (std::size_t i = 0; i < count; ++i) {
    if (sign_of(samples.slope[i], zero) != 0) continue;
    samples.left[i] = sign_of(samples.slope[(i + count - 1) % count], zero);
    samples.right[i] = sign_of(samples.slope[(i + 1) % count], zero);
  }
}

}  // namespace

std::vector<Equilibrium> find_equilibria(const OrientationModel& model, std::size_t samples) {
  if (samples == 0) samples = std::max<std::size_t>(2048, 8 * model.vertex_count);
  const double step = pi / static_cast<double>(samples);
  CircleSamples sampled;
  double largest = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    sampled.theta.push_back(step * static_cast<double>(i));
    sampled.slope.push_back(model.slope(sampled.theta.back()));
    largest = std::max(largest, std::abs(sampled.slope.back()));
  }
  const double zero = unit_slope_zero * largest;
  signs_from_neighbours(sampled, zero);
  sampled.slope_in = [&model](std::size_t, double theta) { return model.slope(theta); };
  std::vector<Equilibrium> equilibria;
  for (const auto& [angle, stable] : circle_roots(sampled, zero))
    equilibria.push_back({angle, stable, model.potential(angle)});
  return equilibria;
}

std::vector<Equilibrium> find_squeeze_equilibria(const Polygon& part) {
  const BisectorSweep sweep = sweep_bisector(part);
  if (!sweep.complete) return find_equilibria(squeeze_field_model(part));
  const double cube = part.radius() * part.radius() * part.radius();
  // The last sample (at pi) is the first again; the piece ending there is the one just left of 0.
  const std::size_t count = sweep.samples.size() - 1;
  CircleSamples sampled;
  for (std::size_t k = 0; k < count; ++k) {
    sampled.theta.push_back(sweep.samples[k].theta);
    sampled.slope.push_back(sweep.samples[k].moment);
  }
  sampled.left.resize(count);
  sampled.right.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const auto& sample = sweep.samples[k];
    const int sign = sign_of(sample.moment, unit_slope_zero);
    sampled.left[k] = sampled.right[k] = sign;
    if (sign != 0) continue;
    // The moment vanishes here (an equilibrium on a breakpoint, or at 0): how it leaves zero on either side is the
    // sign of the one-sided derivative M' = 2 I_chord - U of the piece on that side.
    const auto& before = k == 0 ? sweep.samples.back() : sample;
    const double left_stiffness =
        sweep.pieces[before.piece].evaluate(k == 0 ? pi : sample.theta, before.offset).stiffness;
    const double right_stiffness =
        sweep.pieces[sweep.samples[k + 1].piece].evaluate(sample.theta, sample.offset).stiffness;
    sampled.left[k] = -sign_of(left_stiffness, unit_slope_zero);
    sampled.right[k] = sign_of(right_stiffness, unit_slope_zero);
  }
  // Interval k lies inside the piece of its right-hand sample (bisector_sweep.hpp); the general sweep is the fallback
  // should the closed form not converge.
  sampled.slope_in = [&sweep, &part](std::size_t k, double theta) {
    const auto& right = sweep.samples[k + 1];
    const BisectorPiece::Value value = sweep.pieces[right.piece].evaluate(theta, sweep.samples[k].offset);
    return value.converged ? value.moment : unit_squeeze_state(part, theta).moment;
  };
  std::vector<Equilibrium> equilibria;
  for (const auto& [angle, stable] : circle_roots(sampled, unit_slope_zero)) {
    // The potential in closed form on the piece that holds the angle.
    const auto it = std::upper_bound(sweep.samples.begin(), sweep.samples.end() - 1, angle,
                                     [](double a, const BisectorSweep::Sample& s) { return a < s.theta; });
    const auto& right = *it;
    const auto& left = *(it - 1);
    const BisectorPiece::Value value = sweep.pieces[right.piece].evaluate(angle, left.offset);
    const double potential = value.converged ? value.potential : unit_squeeze_state(part, angle).potential;
    equilibria.push_back({angle, stable, cube * potential});
  }
  return equilibria;
}

std::vector<Equilibrium> find_gripper_equilibria(const Polygon& part) {
  std::vector<Equilibrium> equilibria;
  for (const auto& e : diameter_equilibria(convex_hull(part.unit_vertices()), unit_slope_zero))
    equilibria.push_back({e.angle, e.stable, part.radius() * e.width});
  return equilibria;
}

double symmetry_period(const OrientationModel& model, const std::vector<Equilibrium>& equilibria) {
  const long stable_count =
      std::count_if(equilibria.begin(), equilibria.end(), [](const Equilibrium& e) { return e.stable; });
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
  analysis.equilibria = device == Device::squeeze_field ? find_squeeze_equilibria(part) : find_gripper_equilibria(part);
  analysis.period = symmetry_period(analysis.model, analysis.equilibria);
  analysis.squeeze_function = SqueezeFunction::build(analysis.equilibria, analysis.period, analysis.error);
  return analysis;
}

}  // namespace iinv::mems
