// The squeeze field's bisecting line, half-centroids, moment and potential (squeeze_field.hpp).
#include "squeeze_field.hpp"

#include <algorithm>
#include <cmath>

namespace iinv::mems {
namespace {

struct SweepEvent {
  double level;
  double intercept_change;
  double slope_change;
};

}  // namespace

double bisecting_offset(const Polygon& part, double theta) {
  const Point direction(std::cos(theta), std::sin(theta));
  const Point normal(-direction.y(), direction.x());
  const auto& vertices = part.vertices();
  const std::size_t n = vertices.size();
  // Work relative to the centroid so that the sums below do not cancel for parts far from the origin.
  const Point& origin = part.centroid();
  std::vector<SweepEvent> events;
  events.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = vertices[i] - origin;
    const Point b = vertices[(i + 1) % n] - origin;
    const double level_a = normal.dot(a), level_b = normal.dot(b);
    if (level_a == level_b) continue;  // parallel to the sweep: contributes no chord length
    const double along_a = direction.dot(a), along_b = direction.dot(b);
    // Along this edge, the chord coordinate is along(c) = intercept + slope * c.
    const double slope = (along_b - along_a) / (level_b - level_a);
    const double intercept = along_a - slope * level_a;
    // Counter-clockwise: an edge going up (in n) bounds the chord on the right (+), one going down on the left (-).
    const double sign = level_b > level_a ? 1.0 : -1.0;
    events.push_back({std::min(level_a, level_b), sign * intercept, sign * slope});
    events.push_back({std::max(level_a, level_b), -sign * intercept, -sign * slope});
  }
  std::sort(events.begin(), events.end(), [](const SweepEvent& x, const SweepEvent& y) { return x.level < y.level; });
  // First pass: the total area by the same arithmetic as the search, so the target is consistent with it.
  auto sweep = [&](double target, bool find) {
    double intercept_sum = 0.0, slope_sum = 0.0, area = 0.0;
    for (std::size_t k = 0; k + 1 < events.size(); ++k) {
      intercept_sum += events[k].intercept_change;
      slope_sum += events[k].slope_change;
      const double low = events[k].level, high = events[k + 1].level;
      if (high <= low) continue;
      const double chord_low = intercept_sum + slope_sum * low;
      const double piece = chord_low * (high - low) + 0.5 * slope_sum * (high - low) * (high - low);
      if (find && area + piece >= target) {
        // Solve chord_low * x + slope_sum * x^2 / 2 = remaining for x in [0, high - low], stably.
        const double remaining = target - area;
        const double discriminant = std::max(0.0, chord_low * chord_low + 2.0 * slope_sum * remaining);
        const double denominator = chord_low + std::sqrt(discriminant);
        const double x = denominator > 0.0 ? 2.0 * remaining / denominator : 0.0;
        return low + std::clamp(x, 0.0, high - low);
      }
      area += piece;
    }
    return find ? (events.empty() ? 0.0 : events.back().level) : area;
  };
  const double total = sweep(0.0, false);
  return normal.dot(origin) + sweep(0.5 * total, true);
}

SqueezeState squeeze_state(const Polygon& part, double theta) {
  SqueezeState state;
  state.theta = theta;
  state.offset = bisecting_offset(part, theta);
  const Point direction(std::cos(theta), std::sin(theta));
  const Point normal(-direction.y(), direction.x());
  const std::vector<Point> below = clip_below(part.vertices(), normal, state.offset);
  state.area_below = below.size() >= 3 ? signed_area(below) : 0.0;
  state.centroid_below = below.size() >= 3 ? loop_centroid(below) : part.centroid();
  state.area_above = part.area() - state.area_below;
  state.centroid_above = state.area_above > 0.0
                             ? Point((part.area() * part.centroid() - state.area_below * state.centroid_below) /
                                     state.area_above)
                             : part.centroid();
  state.moment = 0.5 * part.area() * direction.dot(state.centroid_below - state.centroid_above);
  state.potential = state.area_below * (state.offset - normal.dot(state.centroid_below)) +
                    state.area_above * (normal.dot(state.centroid_above) - state.offset);
  return state;
}

Point squeeze_force(const Polygon& part, double theta, double offset) {
  const Point normal(-std::sin(theta), std::cos(theta));
  const std::vector<Point> below = clip_below(part.vertices(), normal, offset);
  const double area_below = below.size() >= 3 ? signed_area(below) : 0.0;
  return (area_below - (part.area() - area_below)) * normal;
}

}  // namespace iinv::mems
