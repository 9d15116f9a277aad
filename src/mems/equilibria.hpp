#pragma once
/// Equilibria of a device acting on a part, on the part's unit copy (polygon.hpp). For the squeeze field the slope
/// dU/dtheta is sampled piece by piece between the breakpoints where the bisecting line passes a vertex
/// (bisector_sweep.hpp), with closed forms inside each piece, on the circle of line angles; where it vanishes on a
/// sample, the one-sided derivatives of the pieces either side classify it. Sign changes are refined by bisection to
/// 1e-13 rad, and where |slope| dips between samples without a sign change the extremum is located (golden section)
/// to catch pairs of roots closer than the sampling step. The gripper's are exact (gripper.hpp). Dense sampling of
/// the slope is kept as the baseline.
/// Also the symmetry period and the squeeze function (which stable angle each start angle ends in).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "polygon.hpp"

namespace iinv::mems {

/// Which device acts on the part.
enum class Device { squeeze_field, gripper };

/// Readable name of a device ("squeeze", "gripper").
const char* device_name(Device device);

/// A device acting on one part: its potential over the line angle (period pi) and the potential's slope.
struct OrientationModel {
  Device device = Device::squeeze_field;
  std::function<double(double)> potential;
  std::function<double(double)> slope;  ///< dU/dtheta (right derivative where U has kinks)
  std::size_t vertex_count = 0;         ///< sets the sampling density
};

/// The squeeze field acting on `part` (potential: squeeze_field.hpp).
OrientationModel squeeze_field_model(const Polygon& part);
/// The parallel-jaw gripper acting on `part` (potential: the diameter of its convex hull).
OrientationModel gripper_model(const Polygon& part);
/// The model for a device.
OrientationModel orientation_model(const Polygon& part, Device device);

/// One equilibrium angle on [0, pi).
struct Equilibrium {
  double angle = 0.0;
  bool stable = false;  ///< a local minimum of the potential
  double potential = 0.0;
};

/// All equilibria on [0, pi), sorted by angle, by dense sampling of the slope. `samples` = 0 picks
/// max(2048, 8 * vertices). The gripper's method, and the squeeze field's second method.
std::vector<Equilibrium> find_equilibria(const OrientationModel& model, std::size_t samples = 0);

/// All equilibria of the squeeze field on `part` on [0, pi), sorted by angle, piece by piece between breakpoints
/// (about 4n + 3 * pieces closed-form samples and 4n O(n) side checks instead of 8n O(n log n) sweeps).
std::vector<Equilibrium> find_squeeze_equilibria(const Polygon& part);

/// All equilibria of the gripper on `part` on [0, pi), exactly from the hull's breakpoints (gripper.hpp).
std::vector<Equilibrium> find_gripper_equilibria(const Polygon& part);

/// The smallest period T = pi / k (k >= 1) under which the potential and the equilibria repeat.
double symmetry_period(const OrientationModel& model, const std::vector<Equilibrium>& equilibria);

/// The squeeze function on one period: the basins (between unstable angles) and their stable angles, lifted so
/// that unstable(k) < stable(k) < unstable(k + 1) and unstable(count) = unstable(0) + period.
class SqueezeFunction {
 public:
  /// Builds it from equilibria on [0, pi); nullopt with `error` when they do not alternate or none is stable.
  static std::optional<SqueezeFunction> build(const std::vector<Equilibrium>& equilibria, double period,
                                              std::string& error);
  double period() const { return period_; }
  /// Number of stable angles per period.
  std::size_t count() const { return stable_.size(); }
  /// k-th stable angle of the lift, any integer k (k outside [0, count) shifts by whole periods).
  double stable(long k) const;
  /// k-th unstable angle of the lift (basin k is [unstable(k), unstable(k + 1))).
  double unstable(long k) const;
  /// Index k of the basin containing theta (on the lift).
  long basin_of(double theta) const;
  /// The stable angle reached from theta (on the same lift as theta).
  double apply(double theta) const { return stable(basin_of(theta)); }

 private:
  double period_ = 0.0;
  std::vector<double> stable_;
  std::vector<double> unstable_;
};

/// Everything about one part under one device.
struct DeviceAnalysis {
  OrientationModel model;
  std::vector<Equilibrium> equilibria;
  double period = 0.0;
  std::optional<SqueezeFunction> squeeze_function;
  std::string error;  ///< why squeeze_function is empty
};

/// Equilibria, symmetry period and squeeze function of `part` under `device`.
DeviceAnalysis analyse(const Polygon& part, Device device);

}  // namespace iinv::mems
