// bench_sim_step: one simulator tick of two robots on the arena (physics substeps + both robots'
// range sensors and 180-ray vision), without LCM.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "common/map_io.hpp"
#include "common/ray_caster.hpp"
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

// One robot's 180 vision rays (240 in) from free cells of the arena: the plain traversal against
// the distance-field caster the simulator uses (same answers: tests/common/ray_caster_test.cpp).
template <bool kFast>
void BM_VisionRays(benchmark::State& state) {
  const pe::MapData map = pe::LoadMap(std::string(PE_SOURCE_DIR) + "/maps/arena.yaml");
  const pe::StaticRayCaster caster(map.grid);
  std::mt19937_64 rng(1);
  std::vector<pe::Vec2> origins;
  while (origins.size() < 64) {
    const int x = static_cast<int>(rng() % map.grid.width());
    const int y = static_cast<int>(rng() % map.grid.height());
    if (!map.grid.IsOccupied(x, y)) origins.push_back(map.grid.CellCenter(x, y));
  }
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const pe::Vec2& o = origins[i++ % origins.size()];
    for (int r = 0; r < 180; ++r) {
      const double a = r * 2.0 * pe::kPi / 180.0;
      const pe::Vec2 dir(std::cos(a), std::sin(a));
      sum += kFast ? caster.Cast(o, dir, 6.096) : pe::CastRay(map.grid, o, dir, 6.096);
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetLabel(kFast ? "StaticRayCaster, 180 rays x 240 in" : "CastRay, 180 rays x 240 in");
}
BENCHMARK(BM_VisionRays<false>)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VisionRays<true>)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
