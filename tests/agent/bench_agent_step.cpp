// Cost of one Firmware::Step() on the default 600 x 600 world with 180 vision rays: a wall-lined
// room with obstacles and the other robot in sight, the robot moving along a line. The firmware is
// pe_agent's (the role's behaviour layer and the planner, MakeFirmwareParts) with every setting
// at the agent's default (AgentConfig{}), the planner's printed in the context.

#include <benchmark/benchmark.h>

#include "agent/firmware.hpp"
#include "agent/parts.hpp"
#include "agent/settings_schema.hpp"
#include "agent/tasks/mapping_task.hpp"
#include "test_world.hpp"

namespace {

using namespace pe;
using namespace pe::agent;
constexpr double kIn = kMetresPerInch;

void BM_AgentStep(benchmark::State& st, Role role) {
  AgentConfig c = fake::TestConfig(role, role == Role::kEvader ? "evader" : "pursuer");
  fake::TestWorld w = fake::EmptyWorld(c);
  for (int i = 0; i < 12; ++i) {
    const double x = 60 + 40 * i;
    fake::FillBox(w.grid, {x * kIn, (100 + 30 * (i % 4)) * kIn},
                  {(x + 20) * kIn, (400 - 20 * (i % 3)) * kIn});
  }
  w.other = Pose2{300 * kIn, 500 * kIn, 0.0};
  w.other_id = role == Role::kEvader ? "pursuer" : "evader";
  w.other_class = role == Role::kEvader ? RobotClass::kPursuer : RobotClass::kEvader;
  // Pre-built frames along a path so the map keeps changing.
  std::vector<SensorFrame> frames;
  for (int i = 0; i < 200; ++i) {
    frames.push_back(fake::MakeFrame(c, w, {(40 + 2.5 * i) * kIn, (40 + 2.0 * i) * kIn, 0.6}, i));
  }
  Firmware fw(c, std::nullopt, MakeFirmwareParts(c));
  std::int64_t tick = 0;
  for (auto _ : st) {
    SensorFrame f = frames[static_cast<std::size_t>(tick % 200)];
    f.tick = tick;
    f.utime_us = tick * 50000;
    benchmark::DoNotOptimize(fw.Step(f));
    ++tick;
  }
  st.counters["map_cells"] = 600 * 600;
  st.counters["rays"] = c.vision.rays;
  st.counters["tick_hz"] = c.timing.tick_hz;
}

BENCHMARK_CAPTURE(BM_AgentStep, evader, Role::kEvader)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AgentStep, pursuer, Role::kPursuer)->Unit(benchmark::kMicrosecond);

// The mapping task's vision rays (180 per frame) into a belief that a drive along a path has
// already filled in, as late in an episode.
void BM_IntegrateRays(benchmark::State& st) {
  AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld w = fake::EmptyWorld(c);
  for (int i = 0; i < 12; ++i) {
    const double x = 60 + 40 * i;
    fake::FillBox(w.grid, {x * kIn, (100 + 30 * (i % 4)) * kIn},
                  {(x + 20) * kIn, (400 - 20 * (i % 3)) * kIn});
  }
  std::vector<SensorFrame> frames;
  for (int i = 0; i < 200; ++i) {
    frames.push_back(fake::MakeFrame(c, w, {(40 + 2.5 * i) * kIn, (40 + 2.0 * i) * kIn, 0.6}, i));
  }
  OccupancyGrid belief(600, 600, kIn, Vec2::Zero());
  for (const SensorFrame& f : frames) IntegrateRays(f, belief);
  std::size_t k = 0;
  for (auto _ : st) {
    IntegrateRays(frames[k++ % frames.size()], belief);
    benchmark::ClobberMemory();
  }
  st.counters["rays"] = c.vision.rays;
}
BENCHMARK(BM_IntegrateRays)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> keys = pe::agent::kBenchmarkKeys;
  keys.insert(keys.end(), {"sensors.vision_rays", "timing.tick_hz", "behaviour.explore_seeds"});
  for (const auto& [key, value] : pe::agent::SettingValues(pe::agent::AgentConfig{}, keys)) {
    benchmark::AddCustomContext(key, value);
  }
  benchmark::AddCustomContext("map", "600 x 600 cells of 1 in, 12 boxes");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
