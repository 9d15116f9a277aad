// The discrete array's angular error (array_slack.hpp); the derivation is in docs/mems.md.
#include "array_slack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iinv::mems {

ArrayAngleError array_angle_error(const ArrayGeometry& array, const Polygon& part, const DeviceAnalysis& analysis) {
  ArrayAngleError error;
  const double cell_area = array.cell_width * array.cell_height;
  // A segment of length s crosses about s (|cos| / w + |sin| / h) cells; the worst direction gives s (1/w + 1/h).
  const double cells_per_length = 1.0 / array.cell_width + 1.0 / array.cell_height;
  // Outline: the cells along a straight edge are equidistributed in how much of them lies outside, so their
  // count-by-centre errors telescope (a lattice line's discrepancy is O(1) cells, not O(sqrt(cells))): each edge
  // contributes one error of about a cell's area, uniform in [-wh/2, wh/2] (sigma wh / sqrt(12)), at the lever of
  // the edge's midpoint. Edges are taken as independent.
  double outline_variance = 0.0;
  const auto& v = part.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point middle = 0.5 * (v[i] + v[(i + 1) % v.size()]) - part.centroid();
    outline_variance += cell_area * cell_area / 12.0 * middle.squaredNorm();
    error.outline_cells += (v[(i + 1) % v.size()] - v[i]).norm() * cells_per_length;
  }
  // The squeeze line: along it the same telescoping holds, leaving the cells at its two ends, where a cell pushes
  // entirely by its centre's side (error uniform in [-wh, wh], sigma 2 wh / sqrt(12)) at a lever of half the chord;
  // the chord is at most the part's extent 2R.
  const double chord = 2.0 * part.radius();
  error.line_cells = chord * cells_per_length;
  const double line_variance = 2.0 * 4.0 * cell_area * cell_area / 12.0 * (chord * chord / 4.0);
  error.moment_error = 3.0 * std::sqrt(outline_variance + line_variance);
  // Stiffness: U'' = dM/dtheta at each stable angle, by a central difference of the exact moment.
  error.stiffness = std::numeric_limits<double>::infinity();
  constexpr double h = 1e-5;
  for (const Equilibrium& e : analysis.equilibria) {
    if (!e.stable) continue;
    const double curvature = (analysis.model.slope(e.angle + h) - analysis.model.slope(e.angle - h)) / (2.0 * h);
    error.stiffness = std::min(error.stiffness, curvature);
  }
  error.angle = error.stiffness > 0.0 && std::isfinite(error.stiffness) ? error.moment_error / error.stiffness
                                                                        : std::numeric_limits<double>::infinity();
  return error;
}

}  // namespace iinv::mems
