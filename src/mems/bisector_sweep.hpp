#pragma once
/// The squeeze field's moment over [0, pi] as a chain of smooth pieces. A breakpoint is an angle where the
/// area-bisecting line passes a vertex; between breakpoints every vertex stays on its side, so the edges the line
/// crosses are fixed and the area below is a quadratic in the offset with closed-form coefficients. Inside a piece
/// the offset, moment and potential cost O(crossed edges) instead of the O(n log n) sweep of bisecting_offset.

#include <cstddef>
#include <memory>
#include <vector>

#include "polygon.hpp"

namespace iinv::mems {

/// One smooth piece: which vertices are below the line, and the parts of the shoelace sums that do not move.
class BisectorPiece {
 public:
  /// The piece for the given below/above classification of the vertices of the part's unit copy.
  BisectorPiece(std::shared_ptr<const std::vector<Point>> centred, double area, const std::vector<char>& below);

  /// The line's state inside the piece at angle theta (offset relative to the centroid).
  struct Value {
    double offset = 0.0;
    double moment = 0.0;     ///< dU/dtheta, as SqueezeState::moment
    double potential = 0.0;  ///< U, as SqueezeState::potential
    double stiffness = 0.0;  ///< dM/dtheta = 2 (chord's second moment about its centre) - U
    bool converged = false;  ///< false when theta is far outside the piece and the offset equation failed
  };
  /// Evaluates the closed forms at theta; `offset_guess` starts the Newton iteration (the area is quadratic in the
  /// offset inside a piece, so from a neighbouring angle it converges in two or three steps).
  Value evaluate(double theta, double offset_guess) const;

 private:
  struct CrossedEdge {
    std::size_t from;  // the edge from vertex `from` to `from + 1`
    bool exits;        // from below to above (counter-clockwise)
  };
  std::shared_ptr<const std::vector<Point>> centred_;
  double half_area_ = 0.0;
  double chain_area2_ = 0.0;             // sum of cross(a, b) over edges with both ends below
  Point chain_moment6_ = Point::Zero();  // sum of cross(a, b) (a + b) over those edges
  std::vector<CrossedEdge> crossed_;
  double scale_ = 1.0;
};

/// The moment sampled piece by piece over [0, pi], on the part's unit copy (Polygon::unit_vertices): offsets in
/// radii, moments in radii^3.
struct BisectorSweep {
  struct Sample {
    double theta = 0.0;
    double moment = 0.0;
    double offset = 0.0;    ///< bisecting offset relative to the centroid (a good Newton start nearby)
    std::size_t piece = 0;  ///< the piece valid on [previous sample, this sample]
  };
  std::vector<BisectorPiece> pieces;
  std::vector<Sample> samples;      ///< sorted by theta, first at 0, last at pi
  std::vector<double> breakpoints;  ///< where the bisecting line passes a vertex, located to 1e-14 rad
  bool complete = false;            ///< false when the piece count ran away (degenerate input): use dense sampling
};

/// Marches over [0, pi] with step pi / (4 max(n, 16)), checking every vertex's side at each step; a side change
/// is located by bisection and starts a new piece; each piece also gets `samples_per_piece` - 1 interior samples.
/// A vertex that crosses the line and returns within one step is missed (as by any sampling; see docs/mems.md).
BisectorSweep sweep_bisector(const Polygon& part, std::size_t samples_per_piece = 4);

}  // namespace iinv::mems
