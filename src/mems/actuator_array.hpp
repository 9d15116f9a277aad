#pragma once
/// A discrete MEMS actuator array (docs/mems.md, "Array") and the part's quasi-static motion on it.
///
/// Cells are rectangles (default 180 x 240 um) on a grid; a cell under the part (its centre inside the part's
/// outline) pushes the part at its centre with `cell_force` (default 10 uN) in its commanded direction. The part
/// moves quasi-statically, as under viscous support friction uniform over its area: velocity = F / (b A) and
/// angular velocity = M / (b J), A the area, J the polar moment, b chosen so that a fully one-sided field moves
/// the part at `speed_scale` (default 1 mm/s). Time steps are `time_step` seconds.
///
/// SPMD program: the host broadcasts one message per squeeze, the line l quantised to the array's resolution;
/// every cell decodes it and decides from its own row and column alone on which side of l it lies, pushing
/// perpendicularly toward l. `broadcast_budget` gives the message size in bits.

#include <cstdint>
#include <vector>

#include "polygon.hpp"

namespace iinv::mems {

/// Size and layout of the array.
struct ArrayGeometry {
  int rows = 100;
  int columns = 110;
  double cell_width = 180e-6;   ///< along x (m)
  double cell_height = 240e-6;  ///< along y (m)
  double cell_force = 10e-6;    ///< N
  /// Centre of the cell in `row`, `column` (the array's lower-left corner is the origin).
  Point cell_centre(int row, int column) const { return {(column + 0.5) * cell_width, (row + 0.5) * cell_height}; }
  Point centre() const { return {0.5 * columns * cell_width, 0.5 * rows * cell_height}; }
  double diagonal() const;
  std::int64_t cell_count() const { return static_cast<std::int64_t>(rows) * columns; }
};

/// A grid of about `cells` cells (rows x columns, as square in millimetres as the cell shape allows).
ArrayGeometry array_with_cells(std::int64_t cells);

/// The squeeze line in the array's frame: direction `angle` (rad) through the point at signed distance `offset`
/// (m) from the array's centre along the line's normal (-sin, cos).
struct SqueezeLine {
  double angle = 0.0;
  double offset = 0.0;
};

/// The size of the broadcast message and how it is split.
struct BroadcastBudget {
  int angle_bits = 0;           ///< angle in [0, pi) to a resolution min(slack, pitch / diagonal)
  int offset_bits = 0;          ///< offset in [-diagonal/2, diagonal/2] to half the smallest pitch
  int bits_per_step = 0;        ///< angle_bits + offset_bits: one message per squeeze
  std::int64_t steps = 0;       ///< squeezes in the plan
  std::int64_t total_bits = 0;  ///< bits_per_step * steps
  double angle_resolution = 0.0;
  double offset_resolution = 0.0;
};

/// Bits broadcast per step for a plan of `plan_length` squeezes with angular slack `plan_slack` on `array`:
/// the line must be placed so that every cell decides its side as with the exact line (position error below half a
/// pitch across the whole array) and within the plan's slack. Feeds the `bits` of the broadcast in mems.iinv.
BroadcastBudget broadcast_budget(const ArrayGeometry& array, std::int64_t plan_length, double plan_slack);

/// The message: quantised angle and offset.
struct BroadcastMessage {
  std::uint64_t angle_code = 0;
  std::uint64_t offset_code = 0;
};

/// Quantises a line into a message (clamped to the representable range).
BroadcastMessage encode_line(const ArrayGeometry& array, const BroadcastBudget& budget, const SqueezeLine& line);
/// The line a message stands for.
SqueezeLine decode_line(const ArrayGeometry& array, const BroadcastBudget& budget, const BroadcastMessage& message);

/// The SPMD program of one cell: its push (N, array frame) from its row, column and the decoded line.
Point cell_push(const ArrayGeometry& array, const SqueezeLine& line, int row, int column);

/// Net force (N) and moment (N m, about `reference`) of the cells under a part, and how many cells there are.
struct Wrench {
  Point force = Point::Zero();
  double moment = 0.0;
  std::int64_t cells_under = 0;
};

/// Scanline method: per row of cells, the part's interior is a union of x-intervals (edge crossings), each split
/// by the line into at most two runs of equal push, summed in closed form. O(rows * edges).
Wrench array_wrench(const ArrayGeometry& array, const SqueezeLine& line, const std::vector<Point>& outline,
                    const Point& reference);
/// Baseline: every cell against every edge (ray casting) with `cell_push` per cell. O(cells * edges).
Wrench array_wrench_naive(const ArrayGeometry& array, const SqueezeLine& line, const std::vector<Point>& outline,
                          const Point& reference);

/// A part's pose on the array: its frame's origin (the polygon's centroid is at `position`) and rotation.
struct Pose {
  Point position = Point::Zero();
  double angle = 0.0;
};

/// Settings of the motion.
struct MotionSettings {
  double speed_scale = 1e-3;   ///< m/s under a fully one-sided field
  double time_step = 0.02;     ///< s
  int max_steps = 20000;       ///< 400 s; a part still moving then is reported unsettled
  int settle_steps = 200;      ///< window (4 s): a candidate when the net motion over a window is below the thresholds
  int min_steps = 1500;        ///< never settle earlier: a part starting near an unstable angle turns slowly at first
  double settle_angle = 1e-4;  ///< rad of net turn per window (a part creeping at 2.5e-5 rad/s is still moving)
  double settle_distance = 1e-7;  ///< m of net travel per window
  /// A candidate has settled when the continuous field's moment grows across +-settle_probe (rad) about its line
  /// angle (a convex potential there): slow motion near an unstable equilibrium is therefore never taken for rest.
  double settle_probe = 1e-4;
  bool naive = false;  ///< use the every-cell baseline (for benchmarks and cross-checks)
  /// Compare the array's wrench with the continuous field's at every step (array_error.hpp); costs one clip per step.
  bool measure_error = false;
};

/// Outcome of one squeeze on the array.
struct ArrayRun {
  Pose final_pose;
  int steps = 0;
  bool settled = false;
  bool left_the_array = false;        ///< some cells under the part fell off the array's edge
  std::vector<Pose> trajectory;       ///< every 10th pose, for pictures
  double largest_moment_error = 0.0;  ///< max |M_array - M_continuous| over the steps (N m), with measure_error
  double largest_force_error = 0.0;   ///< max |F_array - F_continuous| over the steps (N), with measure_error
};

/// Moves `part` (vertices about its centroid) from `start` under squeeze line `line` until it settles.
ArrayRun simulate_squeeze(const ArrayGeometry& array, const Polygon& part, const Pose& start, const SqueezeLine& line,
                          const MotionSettings& settings = {});

/// The part's outline in the array frame at `pose`.
std::vector<Point> outline_at(const Polygon& part, const Pose& pose);

}  // namespace iinv::mems
