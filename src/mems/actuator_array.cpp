// The discrete actuator array: SPMD cell program, broadcast budget, wrenches and motion (actuator_array.hpp).
#include "actuator_array.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "array_error.hpp"
#include "squeeze_field.hpp"

namespace iinv::mems {
namespace {

constexpr double pi = std::numbers::pi;

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

int bits_for(double states) { return states <= 1.0 ? 0 : static_cast<int>(std::ceil(std::log2(states))); }

// Side of the line for a point: negative below (pushed along +n), positive above. Shared by both methods so they
// decide every cell identically.
double side_of(const ArrayGeometry& array, const SqueezeLine& line, const Point& point) {
  const Point normal(-std::sin(line.angle), std::cos(line.angle));
  return normal.dot(point - array.centre()) - line.offset;
}

// Where the row's horizontal centre line crosses an edge, if it does (half-open rule: no double counting).
bool crossing(const Point& a, const Point& b, double y, double& x) {
  if ((a.y() > y) == (b.y() > y)) return false;
  x = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
  return true;
}

void add_run(const ArrayGeometry& array, const SqueezeLine& line, int row, int first, int last, const Point& reference,
             Wrench& wrench) {
  if (last < first) return;
  // Side is monotone along the row: find the first column on the other side by bisection with side_of itself.
  const double first_side = side_of(array, line, array.cell_centre(row, first));
  auto same = [&](int column) {
    const double side = side_of(array, line, array.cell_centre(row, column));
    return (side < 0.0) == (first_side < 0.0) && (side == 0.0) == (first_side == 0.0);
  };
  int low = first, high = last + 1;  // same(low) holds; find the first column in (low, high) where it fails
  if (same(last)) low = last;
  while (high - low > 1) {
    const int middle = low + (high - low) / 2;
    if (same(middle)) low = middle;
    else high = middle;
  }
  const int split = low;  // columns first..split share first's side
  const Point normal(-std::sin(line.angle), std::cos(line.angle));
  auto accumulate = [&](int from, int to) {
    if (to < from) return;
    const Point push = cell_push(array, line, row, from);
    const double count = to - from + 1;
    const Point first_centre = array.cell_centre(row, from);
    // Sum of centres: count * first + cell_width * (0 + 1 + ... + count - 1) along x.
    const Point centre_sum(count * first_centre.x() + array.cell_width * count * (count - 1) / 2,
                           count * first_centre.y());
    wrench.force += count * push;
    wrench.moment += cross(centre_sum - count * reference, push);
    wrench.cells_under += to - from + 1;
  };
  accumulate(first, split);
  if (split < last) {
    // The rest is on the other side (or on the line): it may still contain cells exactly on the line, split again.
    add_run(array, line, row, split + 1, last, reference, wrench);
    wrench.cells_under += 0;
  }
  (void)normal;
}

}  // namespace

double ArrayGeometry::diagonal() const { return std::hypot(columns * cell_width, rows * cell_height); }

ArrayGeometry array_with_cells(std::int64_t cells) {
  ArrayGeometry array;
  cells = std::max<std::int64_t>(cells, 1);
  // columns * width ~ rows * height and rows * columns ~ cells.
  const double rows = std::sqrt(static_cast<double>(cells) * array.cell_width / array.cell_height);
  array.rows = std::max(1, static_cast<int>(std::lround(rows)));
  array.columns = static_cast<int>((cells + array.rows - 1) / array.rows);
  return array;
}

BroadcastBudget broadcast_budget(const ArrayGeometry& array, std::int64_t plan_length, double plan_slack) {
  BroadcastBudget budget;
  const double pitch = std::min(array.cell_width, array.cell_height);
  const double diagonal = array.diagonal();
  // An angle error e moves the line by at most e * diagonal / 2 at the array's corners: keep it below pitch / 2.
  budget.angle_resolution = std::min(plan_slack > 0.0 ? plan_slack : pi, pitch / diagonal);
  budget.offset_resolution = pitch / 2.0;
  budget.angle_bits = bits_for(pi / budget.angle_resolution);
  budget.offset_bits = bits_for(diagonal / budget.offset_resolution + 1.0);
  budget.bits_per_step = budget.angle_bits + budget.offset_bits;
  budget.steps = std::max<std::int64_t>(plan_length, 0);
  budget.total_bits = budget.steps * budget.bits_per_step;
  return budget;
}

BroadcastMessage encode_line(const ArrayGeometry& array, const BroadcastBudget& budget, const SqueezeLine& line) {
  BroadcastMessage message;
  double angle = std::fmod(line.angle, pi);
  if (angle < 0.0) angle += pi;
  const double angle_levels = std::ldexp(1.0, budget.angle_bits);
  message.angle_code = static_cast<std::uint64_t>(std::fmod(std::round(angle / pi * angle_levels), angle_levels));
  const double offset_levels = std::ldexp(1.0, budget.offset_bits) - 1.0;
  const double half = array.diagonal() / 2.0;
  const double fraction = std::clamp((line.offset + half) / (2.0 * half), 0.0, 1.0);
  message.offset_code = static_cast<std::uint64_t>(std::round(fraction * offset_levels));
  return message;
}

SqueezeLine decode_line(const ArrayGeometry& array, const BroadcastBudget& budget, const BroadcastMessage& message) {
  SqueezeLine line;
  line.angle = static_cast<double>(message.angle_code) / std::ldexp(1.0, budget.angle_bits) * pi;
  const double offset_levels = std::max(1.0, std::ldexp(1.0, budget.offset_bits) - 1.0);
  const double half = array.diagonal() / 2.0;
  line.offset = static_cast<double>(message.offset_code) / offset_levels * 2.0 * half - half;
  return line;
}

Point cell_push(const ArrayGeometry& array, const SqueezeLine& line, int row, int column) {
  const double side = side_of(array, line, array.cell_centre(row, column));
  if (side == 0.0) return Point::Zero();
  const Point normal(-std::sin(line.angle), std::cos(line.angle));
  return (side < 0.0 ? array.cell_force : -array.cell_force) * normal;
}

Wrench array_wrench(const ArrayGeometry& array, const SqueezeLine& line, const std::vector<Point>& outline,
                    const Point& reference) {
  Wrench wrench;
  double low_y = outline.front().y(), high_y = low_y;
  for (const Point& p : outline) {
    low_y = std::min(low_y, p.y());
    high_y = std::max(high_y, p.y());
  }
  const int first_row = std::max(0, static_cast<int>(std::floor(low_y / array.cell_height - 0.5)));
  const int last_row = std::min(array.rows - 1, static_cast<int>(std::ceil(high_y / array.cell_height - 0.5)));
  std::vector<double> crossings;
  for (int row = first_row; row <= last_row; ++row) {
    const double y = (row + 0.5) * array.cell_height;
    crossings.clear();
    for (std::size_t i = 0; i < outline.size(); ++i) {
      double x;
      if (crossing(outline[i], outline[(i + 1) % outline.size()], y, x)) crossings.push_back(x);
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Centres strictly inside (x_left, x_right): the same test ray casting applies (odd crossings to the right).
      const double left = crossings[k] / array.cell_width - 0.5, right = crossings[k + 1] / array.cell_width - 0.5;
      int first = static_cast<int>(std::floor(left)) + 1;
      int last = static_cast<int>(std::ceil(right)) - 1;
      first = std::max(first, 0);
      last = std::min(last, array.columns - 1);
      add_run(array, line, row, first, last, reference, wrench);
    }
  }
  return wrench;
}

Wrench array_wrench_naive(const ArrayGeometry& array, const SqueezeLine& line, const std::vector<Point>& outline,
                          const Point& reference) {
  Wrench wrench;
  for (int row = 0; row < array.rows; ++row) {
    for (int column = 0; column < array.columns; ++column) {
      const Point centre = array.cell_centre(row, column);
      bool inside = false;
      for (std::size_t i = 0; i < outline.size(); ++i) {
        double x;
        if (crossing(outline[i], outline[(i + 1) % outline.size()], centre.y(), x) && x > centre.x()) inside = !inside;
      }
      if (!inside) continue;
      const Point push = cell_push(array, line, row, column);
      wrench.force += push;
      wrench.moment += cross(centre - reference, push);
      ++wrench.cells_under;
    }
  }
  return wrench;
}

std::vector<Point> outline_at(const Polygon& part, const Pose& pose) {
  std::vector<Point> local;
  local.reserve(part.size());
  for (const Point& v : part.vertices()) local.push_back(v - part.centroid());
  return transformed(local, pose.angle, pose.position);
}

ArrayRun simulate_squeeze(const ArrayGeometry& array, const Polygon& part, const Pose& start, const SqueezeLine& line,
                          const MotionSettings& settings) {
  ArrayRun run;
  Pose pose = start;
  const double cell_area = array.cell_width * array.cell_height;
  // b such that a fully one-sided field (force density f = cell_force / cell_area) moves at speed_scale.
  const double density = array.cell_force / cell_area;
  const double viscosity = density / settings.speed_scale;
  Pose window_start = pose;
  for (int step = 0; step < settings.max_steps; ++step) {
    if (step % 10 == 0) run.trajectory.push_back(pose);
    const std::vector<Point> outline = outline_at(part, pose);
    const Wrench wrench = settings.naive ? array_wrench_naive(array, line, outline, pose.position)
                                         : array_wrench(array, line, outline, pose.position);
    if (settings.measure_error) {
      const Wrench smooth = continuous_wrench(array, line, outline, pose.position);
      run.largest_moment_error = std::max(run.largest_moment_error, std::abs(wrench.moment - smooth.moment));
      run.largest_force_error = std::max(run.largest_force_error, (wrench.force - smooth.force).norm());
    }
    const Point velocity = wrench.force / (viscosity * part.area());
    const double spin = wrench.moment / (viscosity * part.polar_moment());
    const Point move = velocity * settings.time_step;
    const double turn = spin * settings.time_step;
    pose.position += move;
    pose.angle += turn;
    run.steps = step + 1;
    const double expected_cells = part.area() / cell_area;
    if (static_cast<double>(wrench.cells_under) < 0.5 * expected_cells) run.left_the_array = true;
    // Net motion over a window, not per step: on the array the wrench is piecewise constant in the pose, so a part at
    // rest chatters by a step back and forth, while a part creeping away from an unstable angle moves steadily.
    if ((step + 1) % settings.settle_steps != 0) continue;
    const bool quiet = std::abs(pose.angle - window_start.angle) < settings.settle_angle &&
                       (pose.position - window_start.position).norm() < settings.settle_distance;
    window_start = pose;
    if (quiet && step + 1 >= settings.min_steps) {
      // Slow is not settled: near an unstable equilibrium the part also turns slowly. It has settled only where the
      // continuous field would hold it, where the potential is convex (dM/dtheta > 0 at its line angle theta); the
      // array's own moment is too rough in the angle (cells switching) for a local test.
      const double theta = line.angle - pose.angle, h = settings.settle_probe;
      if (unit_squeeze_state(part, theta + h).moment - unit_squeeze_state(part, theta - h).moment > 0.0) {
        run.settled = true;
        break;
      }
    }
  }
  run.trajectory.push_back(pose);
  run.final_pose = pose;
  return run;
}

}  // namespace iinv::mems
