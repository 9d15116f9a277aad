// The simulator's costs, each a ratio against a baseline run in the same process:
// - the reorientation scene (synch-online: behaviours, sensing, recording) against the same world (the same
//   bodies, floor friction and traction) stepped with no agents (target: at most 1.5 times the cost);
// - trials per second at -j2 against -j1 (target: a speed-up of at least 1.8 on 2 free cores);
// - one equivalence check of two protocols with 200 trials each, in seconds (target: under a minute),
//   with the time step and the simulated time per trial beside it.
#include <benchmark/benchmark.h>

#include <chrono>

#include "sim/campaign/campaign.hpp"

namespace {

using namespace iinv::sim;
using Clock = std::chrono::steady_clock;

struct Fixture {
  std::unique_ptr<LoadedSpec> spec = load_spec(std::string(IINV_SOURCE_DIR) + "/specs/sim/reorientation-sim.iinv");
  ScenarioSettings settings;
  BehaviourRegistry registry = standard_behaviours();
  std::optional<ProtocolBinding> binding;
  Fixture() {
    iinv::diag::Diagnostics diags;
    settings = *scenario_settings(*spec, "couch");
    binding = bind_protocol(*spec->model.protocol("synch-online"), spec->model.skills, spec->model.resources, registry,
                            diags, {});
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// 10 s of simulated time at 4 ms, with and without the agents, alternating in each iteration so that
// both see the same machine load; argument 0: ideal wheels (the scenario's), 1: Coulomb traction with the
// DC drive line (docs/simulator.md, "Wheel traction"), in both worlds.
void behaviour_overhead(benchmark::State& state) {
  Fixture& f = fixture();
  ScenarioSettings settings = f.settings;
  settings.time_limit = 1e9;
  if (state.range(0) == 1) {
    settings.traction = WheelTraction::coulomb;
    settings.drive_free_speed = 0.6;
  }
  const int steps = 2500;
  double with_agents = 0, bare = 0;
  for (auto _ : state) {
    for (bool agents : {true, false}) {
      const auto start = Clock::now();
      ReorientationTrial trial(*f.binding, settings, 0, f.registry, agents, agents ? 0.25 : 0.0);
      for (int i = 0; i < steps; ++i) trial.step();
      benchmark::DoNotOptimize(trial.steps());
      (agents ? with_agents : bare) += seconds_since(start);
    }
  }
  state.counters["steps_per_s_with_agents"] = steps * static_cast<double>(state.iterations()) / with_agents;
  state.counters["steps_per_s_bare_world"] = steps * static_cast<double>(state.iterations()) / bare;
  state.counters["cost_ratio"] = with_agents / bare;
  state.counters["cost_ratio_target_at_most"] = 1.5;
}
BENCHMARK(behaviour_overhead)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(4);

void thread_speedup(benchmark::State& state) {
  Fixture& f = fixture();
  ScenarioSettings settings = f.settings;
  settings.trials = 16;
  iinv::diag::Diagnostics diags;
  double one = 0, two = 0;
  for (auto _ : state) {
    for (unsigned threads : {1U, 2U}) {
      CampaignOptions options;
      options.threads = threads;
      const auto start = Clock::now();
      benchmark::DoNotOptimize(run_campaign(*f.spec, "local-offline", settings, options, diags, {}));
      (threads == 1 ? one : two) += seconds_since(start);
    }
  }
  state.counters["trials_per_s_j1"] = 16.0 * static_cast<double>(state.iterations()) / one;
  state.counters["trials_per_s_j2"] = 16.0 * static_cast<double>(state.iterations()) / two;
  state.counters["speedup"] = one / two;
  state.counters["speedup_target_at_least"] = 1.8;
}
BENCHMARK(thread_speedup)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// `iinv sim equiv` of local-offline and synch-online, 200 trials each, on 2 threads.
void equivalence_200(benchmark::State& state) {
  Fixture& f = fixture();
  ScenarioSettings settings = f.settings;
  settings.trials = 200;
  iinv::diag::Diagnostics diags;
  double seconds = 0, simulated = 0;
  for (auto _ : state) {
    CampaignOptions options;
    options.threads = 2;
    const auto start = Clock::now();
    const auto a = run_campaign(*f.spec, "local-offline", settings, options, diags, {});
    options.seed_offset = 1;
    const auto b = run_campaign(*f.spec, "synch-online", settings, options, diags, {});
    benchmark::DoNotOptimize(compare_campaigns(*a, *b, settings));
    seconds += seconds_since(start);
    for (const auto* c : {&*a, &*b})
      for (const auto& o : c->outcomes) simulated += o.end_time;
  }
  state.counters["seconds"] = seconds / static_cast<double>(state.iterations());
  state.counters["seconds_target_below"] = 60;
  state.counters["time_step_s"] = settings.time_step;
  state.counters["mean_simulated_s_per_trial"] = simulated / (400.0 * static_cast<double>(state.iterations()));
}
BENCHMARK(equivalence_200)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
