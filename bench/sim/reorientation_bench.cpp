// The simulator's costs, each a ratio against a baseline run in the same process:
// - the reorientation scene (synch-online: behaviours, sensing, recording) against the same world (the same
//   bodies, floor friction and traction) stepped with no agents (target: at most 1.5 times the cost), and
//   against that world replaying the scene's motor commands, which moves alike without any behaviour;
// - trials per second at -j2 against -j1 (target: a speed-up of at least 1.8 on 2 free cores);
// - one equivalence check of two protocols with 200 trials each, in seconds (target: under a minute),
//   with the time step and the simulated time per trial beside it.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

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

// The with-agents trial's motor commands, step by step, and what it recorded of the scene.
struct RecordedTrial {
  std::vector<std::vector<WheelCommand>> commands;
  std::vector<SceneSample> trajectory;
};

constexpr double record_interval = 0.25;

RecordedTrial record_trial(const Fixture& f, const ScenarioSettings& settings, int steps) {
  RecordedTrial recorded;
  ReorientationTrial trial(*f.binding, settings, 0, f.registry, true, record_interval);
  for (int i = 0; i < steps; ++i) {
    trial.step();
    recorded.commands.push_back(trial.wheel_commands());
  }
  recorded.trajectory = trial.outcome().trajectory;
  return recorded;
}

// The replayed trial must move exactly as the recorded one, or it is not the same physics without behaviours.
void check_replay_moves_alike(const Fixture& f, const ScenarioSettings& settings, const RecordedTrial& recorded) {
  ReorientationTrial replay(*f.binding, settings, 0, f.registry, false, record_interval);
  for (const auto& commands : recorded.commands) replay.step_replaying(commands);
  const auto trajectory = replay.outcome().trajectory;
  bool same = trajectory.size() == recorded.trajectory.size();
  for (std::size_t i = 0; same && i < trajectory.size(); ++i) {
    const Pose2 a = trajectory[i].object, b = recorded.trajectory[i].object;
    same = a.x == b.x && a.y == b.y && a.theta == b.theta;
  }
  if (!same) {
    std::fprintf(stderr, "behaviour_overhead: the replayed wheel commands did not reproduce the trial\n");
    std::abort();
  }
}

// 10 s of simulated time at 4 ms in three worlds, in turn in each iteration so that all see the same machine
// load: with the agents (behaviours, sensing, recording); the same bodies with no agents replaying the first
// world's motor commands, so that everything moves as it did (the cost of the physics of that motion); and
// the same bodies with no agents and no commands (the bare world: nothing moves, so the box's floor friction
// never takes its sliding path). Argument 0: ideal wheels (the scenario's), 1: Coulomb traction with the DC
// drive line (docs/simulator.md, "Wheel traction"), in all three.
void behaviour_overhead(benchmark::State& state) {
  Fixture& f = fixture();
  ScenarioSettings settings = f.settings;
  settings.time_limit = 1e9;
  if (state.range(0) == 1) {
    settings.traction = WheelTraction::coulomb;
    settings.drive_free_speed = 0.6;
  }
  const int steps = 2500;
  const RecordedTrial recorded = record_trial(f, settings, steps);
  check_replay_moves_alike(f, settings, recorded);
  double with_agents = 0, replayed = 0, bare = 0;
  for (auto _ : state) {
    {
      const auto start = Clock::now();
      ReorientationTrial trial(*f.binding, settings, 0, f.registry, true, record_interval);
      for (int i = 0; i < steps; ++i) trial.step();
      benchmark::DoNotOptimize(trial.steps());
      with_agents += seconds_since(start);
    }
    {
      const auto start = Clock::now();
      ReorientationTrial trial(*f.binding, settings, 0, f.registry, false);
      for (const auto& commands : recorded.commands) trial.step_replaying(commands);
      benchmark::DoNotOptimize(trial.steps());
      replayed += seconds_since(start);
    }
    {
      const auto start = Clock::now();
      ReorientationTrial trial(*f.binding, settings, 0, f.registry, false);
      for (int i = 0; i < steps; ++i) trial.step();
      benchmark::DoNotOptimize(trial.steps());
      bare += seconds_since(start);
    }
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["steps_per_s_with_agents"] = steps * iterations / with_agents;
  state.counters["steps_per_s_same_motion"] = steps * iterations / replayed;
  state.counters["steps_per_s_bare_world"] = steps * iterations / bare;
  state.counters["cost_ratio"] = with_agents / bare;
  state.counters["cost_ratio_same_motion"] = with_agents / replayed;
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
