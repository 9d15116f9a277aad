// Planning time for 10, 100, 1000-vertex polygons (piecewise equilibria against the dense-sampling baseline), and
// array steps/s with 11,000 actuators: scanline against the every-cell-against-every-edge baseline. Both baselines
// run in the same process and the ratios are printed at the end; compare ratios, not absolutes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include "mems/actuator_array.hpp"
#include "mems/equilibria.hpp"
#include "mems/planner.hpp"
#include "mems/sorting.hpp"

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

// A regular polygon and a random convex one (hull of points on a circle), `vertices` vertices, 4 mm across.
Polygon regular(int vertices) { return *validate_polygon(regular_polygon(vertices, 2e-3, 0.1)).polygon; }
Polygon random_convex(int vertices, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  std::vector<double> angles;
  for (int i = 0; i < vertices; ++i) angles.push_back(angle(generator));
  std::sort(angles.begin(), angles.end());
  std::vector<Point> points;
  for (double a : angles) points.emplace_back(2e-3 * std::cos(a), 2e-3 * std::sin(a));
  return *validate_polygon(points).polygon;
}

// Whole plans (equilibria, symmetry period, squeeze function, back-chaining) at 1,000 vertices; the baseline is the
// dense-sampling method (8n samples of the slope) for the same part.
void BM_Plan1000(benchmark::State& state) {
  const Polygon part = state.range(0) == 0 ? regular(1000) : random_convex(1000, 7);
  const Device device = state.range(1) == 0 ? Device::squeeze_field : Device::gripper;
  for (auto _ : state) benchmark::DoNotOptimize(plan_orientation(part, device));
}
BENCHMARK(BM_Plan1000)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);
void BM_Dense1000(benchmark::State& state) {
  const Polygon part = state.range(0) == 0 ? regular(1000) : random_convex(1000, 7);
  const OrientationModel model = orientation_model(part, state.range(1) == 0 ? Device::squeeze_field : Device::gripper);
  for (auto _ : state) benchmark::DoNotOptimize(find_equilibria(model));
}
BENCHMARK(BM_Dense1000)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);

void BM_PlanSqueezeField(benchmark::State& state) {
  const Polygon part = random_star(static_cast<int>(state.range(0)), 11);
  for (auto _ : state) benchmark::DoNotOptimize(plan_orientation(part, Device::squeeze_field));
}
BENCHMARK(BM_PlanSqueezeField)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// The previous method, kept as the second method: 8n (at least 2048) O(n log n) samples of the moment.
void BM_EquilibriaDenseBaseline(benchmark::State& state) {
  const Polygon part = random_star(static_cast<int>(state.range(0)), 11);
  const OrientationModel model = squeeze_field_model(part);
  for (auto _ : state) benchmark::DoNotOptimize(find_equilibria(model));
}
BENCHMARK(BM_EquilibriaDenseBaseline)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_EquilibriaPiecewise(benchmark::State& state) {
  const Polygon part = random_star(static_cast<int>(state.range(0)), 11);
  for (auto _ : state) benchmark::DoNotOptimize(find_squeeze_equilibria(part));
}
BENCHMARK(BM_EquilibriaPiecewise)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_PlanGripper(benchmark::State& state) {
  const Polygon part = random_star(static_cast<int>(state.range(0)), 11);
  for (auto _ : state) benchmark::DoNotOptimize(plan_orientation(part, Device::gripper));
}
BENCHMARK(BM_PlanGripper)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// Sorting: the exact search (one line angle per outcome interval) against the 36-angle grid, programs of up to 3
// squeezes. Set 0: the bundled parts (ratchet, 4 x 2 and 4 x 3 mm bars) at a gate tolerance no program meets, so
// both searches run to their bound; set 1: the quadrilateral whose separating turn lies between grid angles
// (sorting_test.cpp), where the exact search stops at 2 squeezes and the grid needs 3.
std::vector<std::pair<std::string, Polygon>> sorting_set(int which) {
  auto make = [](const std::vector<Point>& v) { return *validate_polygon(v).polygon; };
  if (which == 0)
    return {{"ratchet", make({{0, 0},
                              {4e-3, 0},
                              {4e-3, 3e-3},
                              {3e-3, 4e-3},
                              {3e-3, 3e-3},
                              {2e-3, 4e-3},
                              {2e-3, 3e-3},
                              {1e-3, 4e-3},
                              {1e-3, 3e-3},
                              {0, 4e-3}})},
            {"bar-4x2", make(rectangle(4e-3, 2e-3))},
            {"bar-4x3", make(rectangle(4e-3, 3e-3))}};
  return {{"A", make({{0.69e-3, -0.37e-3}, {0.2e-3, 1.4e-3}, {-1.34e-3, 0.22e-3}, {-0.3e-3, -0.63e-3}})},
          {"B", make(rectangle(5e-3, 2.105e-3))}};
}
double sorting_tolerance(int which) { return which == 0 ? 5e-3 : 2e-5; }
void BM_SortExact(benchmark::State& state) {
  const auto parts = sorting_set(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(find_sorting_program(parts, sorting_tolerance(static_cast<int>(state.range(0))), 3));
}
void BM_SortGrid(benchmark::State& state) {
  const auto parts = sorting_set(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(find_sorting_program_grid(parts, sorting_tolerance(static_cast<int>(state.range(0))), 3));
}
BENCHMARK(BM_SortExact)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SortGrid)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void array_steps(benchmark::State& state, bool naive, bool measure = false) {
  const ArrayGeometry array = array_with_cells(11000);
  const Polygon part = random_star(10, 5);
  MotionSettings settings;
  settings.naive = naive;
  settings.measure_error = measure;
  settings.max_steps = 1;
  settings.min_steps = 1;
  Pose pose{array.centre(), 0.3};
  for (auto _ : state) {
    const ArrayRun run = simulate_squeeze(array, part, pose, {0.7, 0.0}, settings);
    pose = run.final_pose;
    benchmark::DoNotOptimize(pose);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_ArrayStepScanline(benchmark::State& state) { array_steps(state, false); }
void BM_ArrayStepNaive(benchmark::State& state) { array_steps(state, true); }
// The scanline step with the continuous wrench computed beside it (simulate's discretisation measurement).
void BM_ArrayStepMeasured(benchmark::State& state) { array_steps(state, false, true); }
BENCHMARK(BM_ArrayStepScanline);
BENCHMARK(BM_ArrayStepNaive);
BENCHMARK(BM_ArrayStepMeasured);

// Keeps every run's wall time per iteration so that main can print the ratios of this same run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.iterations > 0)
        seconds_[run.benchmark_name()] = run.real_accumulated_time / static_cast<double>(run.iterations);
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratio(const std::string& what, const std::string& baseline, const std::string& method) const {
    const auto b = seconds_.find(baseline), m = seconds_.find(method);
    if (b == seconds_.end() || m == seconds_.end() || m->second <= 0.0) return;
    std::printf("%-44s %10.3f ms / %10.3f ms = %7.1fx\n", what.c_str(), 1e3 * b->second, 1e3 * m->second,
                b->second / m->second);
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nratios (baseline / method, wall time per iteration, this run):\n");
  for (const char* size : {"10", "100", "1000"})
    reporter.print_ratio(std::string("equilibria dense / piecewise, n = ") + size,
                         std::string("BM_EquilibriaDenseBaseline/") + size,
                         std::string("BM_EquilibriaPiecewise/") + size);
  for (const char* part : {"0", "1"})
    for (const char* device : {"0", "1"})
      reporter.print_ratio(std::string("1000-gon ") + (part[0] == '0' ? "regular" : "random convex") + ", " +
                               (device[0] == '0' ? "squeeze" : "gripper") + ": dense equilibria / whole plan",
                           std::string("BM_Dense1000/") + part + "/" + device,
                           std::string("BM_Plan1000/") + part + "/" + device);
  reporter.print_ratio("array step naive / scanline, 11,000 cells", "BM_ArrayStepNaive", "BM_ArrayStepScanline");
  reporter.print_ratio("array step measured / scanline (cost of the check)", "BM_ArrayStepMeasured",
                       "BM_ArrayStepScanline");
  reporter.print_ratio("sort grid / exact, bundled parts, no program", "BM_SortGrid/0", "BM_SortExact/0");
  reporter.print_ratio("sort grid / exact, turn between grid angles", "BM_SortGrid/1", "BM_SortExact/1");
  benchmark::Shutdown();
  return 0;
}
