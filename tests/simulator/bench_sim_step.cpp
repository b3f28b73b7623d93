// bench_sim_step: one simulator tick of two robots on the arena (physics substeps + both robots'
// range sensors and 180-ray vision), without LCM.

#include <benchmark/benchmark.h>

#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "simulator/simulation.hpp"

namespace {

void BM_SimTick(benchmark::State& state) {
  const pe::Scenario scenario =
      pe::LoadScenario(std::string(PE_SOURCE_DIR) + "/maps/scenarios/arena_0pct.yaml");
  const pe::MapData map = pe::LoadMap(scenario.map_path);
  pe::sensor_frame_t frames[2];
  std::vector<pe::sim::WheelCommand> cmds = {{1.0, 0.9}, {0.9, 1.0}};
  pe::world_state_t truth;
  std::unique_ptr<pe::sim::Simulation> sim;
  std::int64_t ticks = 0;
  for (auto _ : state) {
    // Restart every 400 ticks so that the robots keep moving (they wander into walls).
    if (!sim || sim->state().over() || sim->tick() % 400 == 0) {
      state.PauseTiming();
      sim = std::make_unique<pe::sim::Simulation>(scenario, map.grid, 1);
      state.ResumeTiming();
    }
    sim->FillFrame(0, frames[0]);
    sim->FillFrame(1, frames[1]);
    sim->Step(cmds);
    sim->FillTruth(truth);
    benchmark::DoNotOptimize(frames);
    ++ticks;
  }
  state.counters["ticks"] = static_cast<double>(ticks);
  state.SetLabel("map=arena.yaml tick_hz=20 substeps=4 robots=2 rays=180");
}
BENCHMARK(BM_SimTick)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
