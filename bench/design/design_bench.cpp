// Design queries against two baselines run in this process (baselines.hpp), on labs of several shapes
// (labs.hpp). Each instance prints a line; each benchmark reports, per shape, the baseline's total time
// over ours. Any difference in the answers aborts the run.
// - front_vs_brute_force: our whole query (the front, every serving certificate kernel-checked, every
//   team tree checked) against enumerating every team; small catalogues, limits of 2.
// - least_vs_cbc: our least team at the default body bound with its checked team tree, against CBC's
//   optimum of the same integer program.
// - front_vs_cbc: our whole query against CBC re-solving the program for the front.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <unistd.h>

#include "baselines.hpp"
#include "design/front.hpp"
#include "design/team_check.hpp"
#include "driver/check.hpp"
#include "labs.hpp"

namespace {

using namespace iinv;
// Times are this thread's CPU time: the machines we measure on are shared, and wall time there measures
// the neighbours. CBC runs in this thread too (no -threads).
using Clock = bench::ThreadClock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

constexpr std::uint64_t our_budget = 200'000;           // search nodes per query: a run that needs more says so
constexpr double cbc_seconds = 20;                      // per least-cost solve
constexpr double cbc_front_seconds = 60;                // per front (the chain of solves)
constexpr std::uint64_t brute_force_nodes = 5'000'000;  // the prover's nodes over all teams of one lab

// IINV_DESIGN_BENCH_ONLY=SHAPE or SHAPE:SEED runs only those instances (for profiling one lab).
bool skipped(bench::Shape shape, std::uint64_t seed) {
  const char* only = std::getenv("IINV_DESIGN_BENCH_ONLY");
  if (!only || !*only) return false;
  const std::string want = only;
  const std::string name = bench::shape_name(shape);
  return want != name && want != name + ":" + std::to_string(seed);
}

// IINV_DESIGN_BENCH_SEEDS=FIRST-LAST runs those seeds instead of 1-3 (labs the search was not measured on).
std::pair<std::uint64_t, std::uint64_t> seeds() {
  const char* range = std::getenv("IINV_DESIGN_BENCH_SEEDS");
  if (!range || !*range) return {1, 3};
  char* end = nullptr;
  const std::uint64_t first = std::strtoull(range, &end, 10);
  const std::uint64_t last = *end == '-' ? std::strtoull(end + 1, nullptr, 10) : first;
  return {first, last};
}

[[noreturn]] void disagree(const std::string& what) {
  std::cerr << "DIFFERENT ANSWERS: " << what << std::endl;
  std::abort();
}

struct Lab {
  driver::CheckedProgram program;
  std::optional<design::TeamProblem> problem;
};

Lab load_lab(bench::Shape shape, std::uint64_t seed, const bench::LabSize& size) {
  const std::string spec = bench::lab_spec(shape, seed, size);
  Lab lab{driver::load_text("lab.iinv", spec), {}};
  if (lab.program.input_errors()) {
    for (const diag::Diagnostic& d : lab.program.diags.items()) std::cerr << d.message << "\n";
    disagree("the generated lab does not elaborate:\n" + spec);
  }
  auto made = design::make_team_problem(lab.program.model, lab.program.model.catalogues.at("lab"),
                                        *lab.program.model.side("task"), {});
  lab.problem = std::move(made.problem);
  if (!lab.problem) disagree("no team problem: " + made.error);
  return lab;
}

std::vector<bench::Point> points(const design::DesignResult& r) {
  std::vector<bench::Point> out;
  for (const design::FrontPoint& p : r.front) out.emplace_back(p.cost, p.bits, p.bodies);
  return out;
}

// A front of a few points in full; a long one (every body more saving a part) by its two ends.
std::string text(const std::vector<bench::Point>& ps) {
  auto point = [](const bench::Point& p) {
    return fmt::format("({},{},{})", std::get<0>(p), std::get<1>(p), std::get<2>(p));
  };
  if (ps.empty()) return "none";
  if (ps.size() > 4) return fmt::format("{} points {} .. {}", ps.size(), point(ps.front()), point(ps.back()));
  std::string s;
  for (const bench::Point& p : ps) s += (s.empty() ? "" : " ") + point(p);
  return s;
}

// IINV_DESIGN_BENCH_REPEAT=N runs our query N times more before the timed run (for profiling one lab: the
// profile is then mostly ours; the reported time is still one run's).
int repeats() {
  const char* n = std::getenv("IINV_DESIGN_BENCH_REPEAT");
  return n && *n ? std::atoi(n) : 0;
}

design::DesignResult our_front_once(const Lab& lab) {
  prover::ProverOptions options;
  options.budget = our_budget;
  return design::run_design(lab.program.model, design::DesignQuery{"task from lab", {"task"}, "lab", {}, {}}, options);
}

design::DesignResult our_front(const Lab& lab) { return our_front_once(lab); }

void profile_repeats(const Lab& lab) {
  for (int i = 0; i < repeats(); ++i) benchmark::DoNotOptimize(our_front_once(lab).nodes);
}

// Per shape: the baseline's time and ours, summed over its instances.
struct Totals {
  std::map<std::string, std::pair<double, double>> by_shape;
  int instances = 0, ours_unfinished = 0, baseline_unfinished = 0, ours_slower = 0;
  void add(bench::Shape s, double baseline, double ours) {
    auto& [b, o] = by_shape[bench::shape_name(s)];
    b += baseline;
    o += ours;
    ++instances;
    if (ours > baseline) ++ours_slower;
  }
  void report(benchmark::State& state) const {
    double b_all = 0, o_all = 0;
    for (const auto& [shape, t] : by_shape) {
      state.counters["x_" + shape] = t.first / t.second;
      b_all += t.first;
      o_all += t.second;
    }
    state.counters["x_all"] = b_all / o_all;
    state.counters["instances"] = instances;
    state.counters["ours_slower_on"] = ours_slower;
    state.counters["ours_unfinished"] = ours_unfinished;
    state.counters["baseline_unfinished"] = baseline_unfinished;
  }
};

void front_vs_brute_force(benchmark::State& state) {
  const bench::LabSize size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 2};
  Totals totals;
  for (auto _ : state) {
    for (bench::Shape shape : bench::all_shapes) {
      for (std::uint64_t seed = seeds().first; seed <= seeds().second; ++seed) {
        if (skipped(shape, seed)) continue;
        const Lab lab = load_lab(shape, seed, size);
        profile_repeats(lab);
        auto start = Clock::now();
        const design::DesignResult r = our_front(lab);
        const double ours = since(start);
        start = Clock::now();
        const bench::BruteForce bf = bench::brute_force_front(*lab.problem, brute_force_nodes);
        const std::vector<bench::Point>& brute = bf.front;
        const double baseline = since(start);
        if (!bf.finished) ++totals.baseline_unfinished;
        if (r.budget_exhausted) {
          ++totals.ours_unfinished;
        } else if (bf.finished && (points(r) != brute || !r.certificates_ok)) {
          disagree(fmt::format("{} seed {}: ours {} brute force {}", bench::shape_name(shape), seed, text(points(r)),
                               text(brute)));
        }
        totals.add(shape, baseline, ours);
        std::cerr << fmt::format(
                         "brute {:<11} {:>2} types x {:>3} agents #{}: front {}; ours {:.4f} s, brute force "
                         "{:.4f} s{}, ratio {:.1f}",
                         bench::shape_name(shape), size.types, size.agents, seed, text(points(r)), ours, baseline,
                         bf.finished ? "" : " (unfinished: node budget)", baseline / ours)
                  << std::endl;
      }
    }
  }
  totals.report(state);
}
BENCHMARK(front_vs_brute_force)
    ->Args({4, 6})
    ->Args({6, 8})
    ->Args({8, 10})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

struct TempDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / fmt::format("iinv-design-cbc-{}", getpid());
  TempDir() { std::filesystem::create_directories(path); }
  ~TempDir() { std::filesystem::remove_all(path); }
};

void least_vs_cbc(benchmark::State& state) {
  const bench::LabSize size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 0};
  const TempDir dir;
  Totals totals;
  for (auto _ : state) {
    for (bench::Shape shape : bench::all_shapes) {
      for (std::uint64_t seed = seeds().first; seed <= seeds().second; ++seed) {
        if (skipped(shape, seed)) continue;
        const Lab lab = load_lab(shape, seed, size);
        const design::TeamProblem& p = *lab.problem;
        auto start = Clock::now();
        prover::Budget budget{our_budget};
        const design::LeastTeam least = design::least_team(p, p.max_bodies, budget);
        const bool proved = least.status != design::LeastTeam::Status::budget &&
                            design::check_team_tree(p, p.max_bodies, least.tree, least.threshold).empty();
        const double ours = since(start);
        const bench::CbcResult c = bench::cbc_least(p, p.max_bodies, dir.path, cbc_seconds);
        const bool served = least.status == design::LeastTeam::Status::found;
        const bool cbc_served = c.feasible && c.cost < p.no_team_cost;
        if (!proved) ++totals.ours_unfinished;
        if (!c.finished) ++totals.baseline_unfinished;
        if (proved && c.finished && (served != cbc_served || (served && least.cost != c.cost))) {
          disagree(fmt::format("{} seed {}: least cost {} vs CBC {}", bench::shape_name(shape), seed,
                               served ? std::to_string(least.cost) : "none",
                               cbc_served ? std::to_string(c.cost) : "none"));
        }
        totals.add(shape, c.seconds, ours);
        std::cerr << fmt::format(
                         "least {:<11} {:>2} types x {:>3} agents #{}: ours {:.4f} s ({}, {}, {} team nodes), "
                         "CBC {:.4f} s ({}), ratio {:.1f}",
                         bench::shape_name(shape), size.types, size.agents, seed, ours,
                         proved ? "proved" : "unfinished", served ? std::to_string(least.cost) : "none", least.nodes,
                         c.seconds,
                         !c.finished  ? "unfinished"
                         : cbc_served ? std::to_string(c.cost)
                                      : "none",
                         c.seconds / ours)
                  << std::endl;
      }
    }
  }
  totals.report(state);
}

void front_vs_cbc(benchmark::State& state) {
  const bench::LabSize size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 0};
  const TempDir dir;
  Totals totals;
  for (auto _ : state) {
    for (bench::Shape shape : bench::all_shapes) {
      for (std::uint64_t seed = seeds().first; seed <= seeds().second; ++seed) {
        if (skipped(shape, seed)) continue;
        const Lab lab = load_lab(shape, seed, size);
        profile_repeats(lab);
        auto start = Clock::now();
        const design::DesignResult r = our_front(lab);
        const double ours = since(start);
        const bench::CbcFront c = bench::cbc_front(*lab.problem, dir.path, cbc_front_seconds);
        const bool proved = !r.budget_exhausted && r.certificates_ok;
        if (!proved) ++totals.ours_unfinished;
        if (!c.finished) ++totals.baseline_unfinished;
        if (proved && c.finished && points(r) != c.front) {
          disagree(fmt::format("{} seed {}: front {} vs CBC {}", bench::shape_name(shape), seed, text(points(r)),
                               text(c.front)));
        }
        totals.add(shape, c.seconds, ours);
        std::cerr << fmt::format(
                         "front {:<11} {:>2} types x {:>3} agents #{}: {} ({}); ours {:.4f} s, CBC {:.4f} s "
                         "({}), ratio {:.1f}",
                         bench::shape_name(shape), size.types, size.agents, seed, text(points(r)),
                         proved ? "proved" : "unfinished", ours, c.seconds, c.finished ? "finished" : "unfinished",
                         c.seconds / ours)
                  << std::endl;
      }
    }
  }
  totals.report(state);
}

#define IINV_CBC_SIZES \
  Args({10, 20})->Args({10, 100})->Args({20, 100})->Args({20, 400})->Args({40, 100})->Args({40, 400})
BENCHMARK(least_vs_cbc)->IINV_CBC_SIZES->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(front_vs_cbc)->IINV_CBC_SIZES->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
