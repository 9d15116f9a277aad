// The squeeze field's bisecting line, half-centroids, moment and potential (squeeze_field.hpp).
#include "squeeze_field.hpp"

#include <algorithm>
#include <cmath>

namespace iinv::mems {
namespace {

// The bisecting offset of the unit copy (centroid at the origin). Sweeping the line across the part, the chord
// length is linear in the offset between two vertex heights, so the area below is quadratic there. The chord is
// evaluated afresh at both ends of each slab from the edges that span it (interpolated within each edge), never
// carried as running sums of slopes and intercepts: an edge nearly parallel to the line has a slope of ~1/rounding,
// and a running sum would keep its cancellation error for every slab after it.
double unit_bisecting_offset(const std::vector<Point>& vertices, double theta) {
  const Point direction(std::cos(theta), std::sin(theta));
  const Point normal(-direction.y(), direction.x());
  const std::size_t n = vertices.size();
  struct Edge {
    double level_low, level_high, along_low, along_high, sign;
  };
  std::vector<Edge> edges;
  std::vector<std::pair<double, int>> events;  // level, +(edge + 1) opens / -(edge + 1) closes
  edges.reserve(n);
  events.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = vertices[i];
    const Point& b = vertices[(i + 1) % n];
    const double level_a = normal.dot(a), level_b = normal.dot(b);
    if (level_a == level_b) continue;  // along the line: bounds no chord over a range of positive width
    // Counter-clockwise: an edge going up (in n) bounds the chord on the right (+), one going down on the left (-).
    const bool up = level_b > level_a;
    edges.push_back({up ? level_a : level_b, up ? level_b : level_a, direction.dot(up ? a : b),
                     direction.dot(up ? b : a), up ? 1.0 : -1.0});
    const int id = static_cast<int>(edges.size());
    events.emplace_back(edges.back().level_low, id);
    events.emplace_back(edges.back().level_high, -id);
  }
  std::sort(events.begin(), events.end());
  auto along = [&](const Edge& e, double level) {
    const double t = std::clamp((level - e.level_low) / (e.level_high - e.level_low), 0.0, 1.0);
    return e.along_low + t * (e.along_high - e.along_low);
  };
  std::vector<int> active;
  auto chord = [&](double level) {
    double sum = 0.0;
    for (int id : active)
      sum += edges[static_cast<std::size_t>(id)].sign * along(edges[static_cast<std::size_t>(id)], level);
    return sum;
  };
  // Slab k: [events[k].level, events[k + 1].level] with the edges active after event k; chord linear across it.
  auto sweep = [&](double target, bool find) {
    active.clear();
    double area = 0.0;
    for (std::size_t k = 0; k + 1 < events.size(); ++k) {
      const int id = events[k].second;
      if (id > 0) {
        active.push_back(id - 1);
      } else {
        active.erase(std::find(active.begin(), active.end(), -id - 1));
      }
      const double low = events[k].first, high = events[k + 1].first;
      if (high <= low) continue;
      const double chord_low = chord(low), chord_high = chord(high), width = high - low;
      const double piece = 0.5 * (chord_low + chord_high) * width;
      if (find && area + piece >= target) {
        // Solve chord_low x + (chord_high - chord_low) x^2 / (2 width) = remaining for x in [0, width], stably.
        const double remaining = target - area;
        const double rate = (chord_high - chord_low) / width;
        const double discriminant = std::max(0.0, chord_low * chord_low + 2.0 * rate * remaining);
        const double denominator = chord_low + std::sqrt(discriminant);
        const double x = denominator > 0.0 ? 2.0 * remaining / denominator : 0.0;
        return low + std::clamp(x, 0.0, width);
      }
      area += piece;
    }
    return find ? (events.empty() ? 0.0 : events.back().first) : area;
  };
  const double total = sweep(0.0, false);
  return sweep(0.5 * total, true);
}

}  // namespace

double bisecting_offset(const Polygon& part, double theta) {
  const Point normal(-std::sin(theta), std::cos(theta));
  return normal.dot(part.centroid()) + part.radius() * unit_bisecting_offset(part.unit_vertices(), theta);
}

SqueezeState unit_squeeze_state(const Polygon& part, double theta) {
  SqueezeState state;
  state.theta = theta;
  state.offset = unit_bisecting_offset(part.unit_vertices(), theta);
  const Point direction(std::cos(theta), std::sin(theta));
  const Point normal(-direction.y(), direction.x());
  const std::vector<Point> below = clip_below(part.unit_vertices(), normal, state.offset);
  const double area = part.unit_area();
  state.area_below = below.size() >= 3 ? signed_area(below) : 0.0;
  state.centroid_below = below.size() >= 3 && state.area_below > 0.0 ? loop_centroid(below) : Point::Zero();
  state.area_above = area - state.area_below;
  // The centroid is the origin: the first moments below and above cancel.
  state.centroid_above =
      state.area_above > 0.0 ? Point(-state.area_below * state.centroid_below / state.area_above) : Point::Zero();
  state.moment = 0.5 * area * direction.dot(state.centroid_below - state.centroid_above);
  state.potential = state.area_below * (state.offset - normal.dot(state.centroid_below)) +
                    state.area_above * (normal.dot(state.centroid_above) - state.offset);
  return state;
}

SqueezeState squeeze_state(const Polygon& part, double theta) {
  SqueezeState state = unit_squeeze_state(part, theta);
  const double s = part.radius();
  const Point normal(-std::sin(theta), std::cos(theta));
  state.offset = normal.dot(part.centroid()) + s * state.offset;
  state.area_below *= s * s;
  state.area_above *= s * s;
  state.centroid_below = part.centroid() + s * state.centroid_below;
  state.centroid_above = part.centroid() + s * state.centroid_above;
  state.moment *= s * s * s;
  state.potential *= s * s * s;
  return state;
}

Point squeeze_force(const Polygon& part, double theta, double offset) {
  const Point normal(-std::sin(theta), std::cos(theta));
  const std::vector<Point> below = clip_below(part.vertices(), normal, offset);
  const double area_below = below.size() >= 3 ? signed_area(below) : 0.0;
  return (area_below - (part.area() - area_below)) * normal;
}

}  // namespace iinv::mems
