#pragma once
/// Simple planar polygons (convex or not): validation with documented normalisation, area, centroid,
/// half-plane clipping, convex hull, rigid transforms. Coordinates are metres.
///
/// Every computation on a part's shape runs on its unit copy (centroid at the origin, largest vertex distance 1), so
/// that results do not depend on where the part is, how it is turned or how large it is; tolerances are then
/// absolute. Sizes (largest extent) from 1e-50 to 1e50 m are represented; outside that range potentials (size^3) and
/// polar moments (size^4) could leave the range of double, and validation says so.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace iinv::mems {

using Point = Eigen::Vector2d;

/// A validated simple polygon: counter-clockwise, no repeated or collinear consecutive vertices,
/// no self-intersection, positive area. Only `validate_polygon` makes one.
class Polygon {
 public:
  /// The vertices, counter-clockwise.
  const std::vector<Point>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  /// Area (positive).
  double area() const { return area_; }
  /// Centroid of the enclosed region.
  const Point& centroid() const { return centroid_; }
  /// Polar second moment of area about the centroid (m^4).
  double polar_moment() const { return polar_moment_; }
  /// Largest distance from the centroid to a vertex.
  double radius() const { return radius_; }
  /// The vertices moved to the centroid and divided by the radius: the frame every analysis works in.
  const std::vector<Point>& unit_vertices() const { return unit_vertices_; }
  /// Area of the unit copy (area() / radius()^2).
  double unit_area() const { return unit_area_; }

 private:
  friend struct PolygonFactory;
  std::vector<Point> vertices_;
  double area_ = 0.0;
  Point centroid_ = Point::Zero();
  double polar_moment_ = 0.0;
  double radius_ = 0.0;
  std::vector<Point> unit_vertices_;
  double unit_area_ = 0.0;
};

/// Smallest and largest part size (largest extent, metres) that validation accepts.
inline constexpr double smallest_part_size = 1e-50;
inline constexpr double largest_part_size = 1e50;

/// Outcome of validation: a polygon, or an error saying what is wrong; plus the normalisations applied.
struct PolygonResult {
  std::optional<Polygon> polygon;
  std::string error;                        ///< empty when `polygon` holds
  std::vector<std::string> normalisations;  ///< e.g. "reversed clockwise vertex order"
};

/// Validates raw vertices. Normalisations (documented, reported): clockwise order is reversed; consecutive
/// repeated vertices (closer than 1e-12 of the part's size, including a closing copy of the first vertex)
/// are merged; vertices collinear with their neighbours are dropped. Errors: fewer than 3 distinct
/// vertices, non-finite coordinates, a size outside [smallest_part_size, largest_part_size], self-intersection
/// (including touching non-adjacent edges), zero area. All tests run on the copy scaled to unit extent.
PolygonResult validate_polygon(const std::vector<Point>& raw_vertices);

/// Signed area of a vertex loop (positive when counter-clockwise).
double signed_area(const std::vector<Point>& vertices);

/// Centroid of the region of a vertex loop of non-zero area.
Point loop_centroid(const std::vector<Point>& vertices);

/// The part of a vertex loop where normal . p <= offset (Sutherland-Hodgman; for a non-convex loop the
/// result may have zero-width bridges, which do not change its area or centroid).
std::vector<Point> clip_below(const std::vector<Point>& vertices, const Point& normal, double offset);

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<Point> convex_hull(const std::vector<Point>& points);

/// The vertices rotated by `angle` (radians, counter-clockwise) about the origin, then translated.
std::vector<Point> transformed(const std::vector<Point>& vertices, double angle, const Point& translation);

/// Vertices of a regular polygon with `sides` sides, circumradius `radius`, one vertex at angle `phase`.
std::vector<Point> regular_polygon(int sides, double radius, double phase = 0.0);

/// Vertices of an axis-aligned rectangle of the given width (x) and height (y) centred at the origin.
std::vector<Point> rectangle(double width, double height);

}  // namespace iinv::mems
