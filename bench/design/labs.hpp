#pragma once
// Generated labs for the design benchmarks: a task protocol `task` and a catalogue `lab`, in several shapes
// chosen to look like labs people have, not like what our search finds easy.
#include <cstdint>
#include <string>
#include <vector>

namespace iinv::bench {

enum class Shape {
  random,       // random inventories, skills and prices (every third sensor provides the one before it)
  specialists,  // each robot carries a drive and one or two sensors; tasks need several: many bodies mix
  correlated,   // robot prices follow what they carry at part prices, within 30%: near-ties everywhere
  substitutes,  // every sensor has two providers, robots carry either: many covers per demand
  scarce,       // every type is limited to a few bodies, a total just above the task's agents
  fleet,        // a few dear all-rounders and many cheap one-sensor drones; parts dearer than drones
};
inline const std::vector<Shape> all_shapes = {Shape::random,      Shape::specialists, Shape::correlated,
                                              Shape::substitutes, Shape::scarce,      Shape::fleet};
const char* shape_name(Shape s);

struct LabSize {
  int types = 0;   // robot types in the catalogue
  int agents = 0;  // agents of the task (array elements counted)
  /// When > 0, every type's limit (brute force needs small ones); otherwise the shape's own.
  int limit = 0;
};

/// The spec text of one lab (seeded; the same seed gives the same lab).
std::string lab_spec(Shape shape, std::uint64_t seed, const LabSize& size);

}  // namespace iinv::bench
