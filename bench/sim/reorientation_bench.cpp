// Steps/s of the reorientation scene (synch-online: behaviours, sensing, recording) against the same
// world stepped with no agents, in the same run; and trials/s of local-offline at 1 and 2 threads.
// Ratios are the point: compare the items' rates printed side by side.
#include <benchmark/benchmark.h>

#include "sim/commands/campaign.hpp"

namespace {

using namespace iinv::sim;

struct Fixture {
  std::unique_ptr<LoadedSpec> spec = load_spec(std::string(IINV_SOURCE_DIR) + "/specs/sim/reorientation-sim.iinv");
  ScenarioSettings settings;
  BehaviourRegistry registry = standard_behaviours();
  std::optional<ProtocolBinding> binding;
  Fixture() {
    iinv::diag::Diagnostics diags;
    settings = *scenario_settings(*spec, "couch", {}, diags);
    settings.time_limit = 1e9;
    binding = bind_protocol(*spec->model.protocol("synch-online"), spec->model.skills, spec->model.resources, registry,
                            diags, {});
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void scene_steps(benchmark::State& state, bool with_agents) {
  Fixture& f = fixture();
  const int steps = 2500;  // 10 s of simulated time at 4 ms
  for (auto _ : state) {
    ReorientationTrial trial(*f.binding, f.settings, 0, f.registry, with_agents, with_agents ? 0.25 : 0.0);
    for (int i = 0; i < steps; ++i) trial.step();
    benchmark::DoNotOptimize(trial.steps());
  }
  state.SetItemsProcessed(state.iterations() * steps);
}
void BM_SceneWithBehaviours(benchmark::State& state) { scene_steps(state, true); }
void BM_SceneBareWorld(benchmark::State& state) { scene_steps(state, false); }
BENCHMARK(BM_SceneWithBehaviours)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceneBareWorld)->Unit(benchmark::kMillisecond);

void BM_LocalOfflineTrials(benchmark::State& state) {
  Fixture& f = fixture();
  ScenarioSettings settings = f.settings;
  settings.time_limit = 60.0;
  settings.trials = 8;
  CampaignOptions options;
  options.threads = static_cast<unsigned>(state.range(0));
  iinv::diag::Diagnostics diags;
  for (auto _ : state) benchmark::DoNotOptimize(run_campaign(*f.spec, "local-offline", settings, options, diags, {}));
  state.SetItemsProcessed(state.iterations() * 8);
}
BENCHMARK(BM_LocalOfflineTrials)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
