// Planning time for 10, 100, 1000-vertex polygons, and array steps/s with 11,000 actuators: scanline against the
// every-cell-against-every-edge baseline in the same run. Compare the reported times as ratios, not absolutes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mems/actuator_array.hpp"
#include "mems/planner.hpp"

using namespace iinv::mems;

namespace {

// A star-shaped (hence simple) polygon with `vertices` vertices and seeded random radii, about 4 mm across.
Polygon random_star(int vertices, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> radius(1.5e-3, 2e-3);
  std::vector<Point> points;
  for (int i = 0; i < vertices; ++i) {
    const double angle = 2 * std::numbers::pi * i / vertices;
    const double r = radius(generator);
    points.emplace_back(r * std::cos(angle), r * std::sin(angle));
  }
  return *validate_polygon(points).polygon;
}

void BM_PlanSqueezeField(benchmark::State& state) {
  const Polygon part = random_star(static_cast<int>(state.range(0)), 11);
  for (auto _ : state) benchmark::DoNotOptimize(plan_orientation(part, Device::squeeze_field));
}
BENCHMARK(BM_PlanSqueezeField)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_PlanGripper(benchmark::State& state) {
  const Polygon part = random_star(static_cast<int>(state.range(0)), 11);
  for (auto _ : state) benchmark::DoNotOptimize(plan_orientation(part, Device::gripper));
}
BENCHMARK(BM_PlanGripper)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void array_steps(benchmark::State& state, bool naive) {
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon part = random_star(10, 5);
  MotionSettings settings;
  settings.naive = naive;
  settings.max_steps = 1;
  settings.min_steps = 1;
  Pose pose{array.centre(), 0.3};
  for (auto _ : state) {
    const ArrayRun run = simulate_squeeze(array, part, pose, {0.7, 0.0}, settings);
    pose = run.final_pose;
    benchmark::DoNotOptimize(pose);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_ArrayStepScanline(benchmark::State& state) { array_steps(state, false); }
void BM_ArrayStepNaive(benchmark::State& state) { array_steps(state, true); }
BENCHMARK(BM_ArrayStepScanline);
BENCHMARK(BM_ArrayStepNaive);

}  // namespace

BENCHMARK_MAIN();
