// Planning cycles per second on the 600x600 arena (maps/arena.yaml, 1 inch cells) with a belief
// map that holds all of the arena's obstacles, from the evader's start to its goal; and, for
// comparison, on a seeded random rectangle field of similar size. The planner, robot and cycles
// per tick are the agent's own (AgentConfig{}, as PlannerTask builds them), printed in the
// context.
//   bench_planner [--benchmark_...]   counter: cycles_per_second
#include <benchmark/benchmark.h>

#include "agent/config.hpp"
#include "agent/planner/obstacle_field.hpp"
#include "agent/planner/planner.hpp"
#include "agent/settings_schema.hpp"
#include "agent/tasks/planner_task.hpp"
#include "common/map_io.hpp"

namespace {

using pe::Vec2;
using pe::planner::Planner;
using pe::planner::PlannerSettings;

constexpr double kIn = pe::kMetresPerInch;

// What the agent runs with.
const pe::agent::AgentConfig kAgent;
const PlannerSettings kSettings = pe::agent::PlannerSettingsFor(kAgent);
const int kCycles = kAgent.planner.cycles_per_tick;  // one lockstep tick's budget

pe::OccupancyGrid ArenaMap() { return pe::LoadMap(PE_SOURCE_DIR "/maps/arena.yaml").grid; }

pe::OccupancyGrid RandomMap() {
  pe::planner::ObstacleFieldSpec spec;
  spec.keep_clear = {Vec2(36 * kIn, 36 * kIn), Vec2(564 * kIn, 36 * kIn),
                     Vec2(36 * kIn, 564 * kIn)};
  return pe::planner::MakeObstacleField(spec, 7);
}

double OccupiedFraction(const pe::OccupancyGrid& g) {
  std::size_t n = 0;
  for (pe::Cell c : g.cells()) n += c == pe::Cell::kOccupied;
  return static_cast<double>(n) / g.cells().size();
}

// Steady planning against a fixed belief (the planner's inner loop).
template <pe::OccupancyGrid (*MakeMap)()>
void BM_PlanningCycles(benchmark::State& state) {
  const pe::OccupancyGrid belief = MakeMap();
  Planner planner(kSettings, kAgent.footprint, 1);
  planner.SetStart({14.24, 1.0, pe::kPi / 2});  // the arena's evader start and goal
  planner.SetGoal(Vec2(1.0, 14.24));
  planner.RunCycles(belief, 1000);  // past the random start
  for (auto _ : state) {
    planner.RunCycles(belief, kCycles);
    benchmark::DoNotOptimize(planner.BestCost());
  }
  state.counters["cycles_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kCycles, benchmark::Counter::kIsRate);
  state.counters["occupied_fraction"] = OccupiedFraction(belief);
  state.counters["best_feasible"] = planner.BestFeasible();
  state.counters["best_length_in"] = planner.Best().length_m / kIn;
}
BENCHMARK(BM_PlanningCycles<ArenaMap>)
    ->Name("BM_PlanningCycles/arena")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanningCycles<RandomMap>)
    ->Name("BM_PlanningCycles/random7")
    ->Unit(benchmark::kMicrosecond);

// One walk operator (a whole path built from scratch, arena, evader start to goal): what a walk
// cycle costs, and how often a walk reaches the goal.
void BM_Walk(benchmark::State& state) {
  const pe::OccupancyGrid belief = ArenaMap();
  Planner planner(kSettings, kAgent.footprint, 1);
  planner.SetStart({14.24, 1.0, pe::kPi / 2});
  planner.SetGoal(Vec2(1.0, 14.24));
  planner.RunCycles(belief, 1);  // builds the clearance map
  std::mt19937_64 rng(5);
  const double band = planner.checker().radii().band_m;
  const pe::planner::OperatorContext ctx{
      &planner.settings(),
      &planner.checker(),
      &planner.clearance(),
      belief.origin() + Vec2(band, band),
      belief.origin() + Vec2(belief.width_m() - band, belief.height_m() - band),
      &rng};
  pe::planner::Path seed;
  seed.knots[0] = Vec2(14.24, 1.0);
  seed.knots[1] = Vec2(1.0, 14.24);
  seed.size = 2;
  std::int64_t reached = 0;
  for (auto _ : state) {
    pe::planner::Path path = seed;
    reached += pe::planner::WalkPath(path, ctx);
    benchmark::DoNotOptimize(path.size);
  }
  state.counters["reached_fraction"] =
      static_cast<double>(reached) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Walk)->Unit(benchmark::kMicrosecond);

// A whole tick as the firmware runs it: a few new occupied cells, the start moves along the best
// path, then 25 cycles. Includes re-evaluating the population after each map change.
void BM_PlanningTicks(benchmark::State& state) {
  const pe::OccupancyGrid truth = ArenaMap();
  pe::OccupancyGrid belief(truth.width(), truth.height(), truth.resolution_m(), truth.origin());
  std::vector<pe::CellIndex> occupied;
  for (int iy = 0; iy < truth.height(); ++iy) {
    for (int ix = 0; ix < truth.width(); ++ix) {
      if (truth.At(ix, iy) == pe::Cell::kOccupied) occupied.push_back({ix, iy});
    }
  }
  // Start with most of the obstacles known; reveal the rest a few cells per tick.
  std::mt19937_64 rng(3);
  std::shuffle(occupied.begin(), occupied.end(), rng);
  std::size_t next = occupied.size() / 2;
  for (std::size_t i = 0; i < next; ++i) belief.Set(occupied[i], pe::Cell::kOccupied);
  Planner planner(kSettings, kAgent.footprint, 1);
  pe::Pose2 pose{14.24, 1.0, pe::kPi / 2};
  planner.SetStart(pose);
  planner.SetGoal(Vec2(1.0, 14.24));
  planner.RunCycles(belief, 1000);
  constexpr int kCellsPerTick = 8;
  for (auto _ : state) {
    const std::size_t end = std::min(next + kCellsPerTick, occupied.size());
    const std::span<const pe::CellIndex> fresh(occupied.data() + next, end - next);
    for (const pe::CellIndex& c : fresh) belief.Set(c, pe::Cell::kOccupied);
    planner.NotifyOccupied(fresh);
    next = end == occupied.size() ? occupied.size() / 2 : end;
    // Creep 1/20 s at 30 in/s towards the first knot.
    const Vec2 to = planner.Best().knots[1] - pose.position();
    if (to.norm() > 0.05) {
      const Vec2 step = to.normalized() * 0.0381;
      pose = {pose.x + step.x(), pose.y + step.y(), std::atan2(to.y(), to.x())};
      planner.SetStart(pose);
    }
    planner.RunCycles(belief, kCycles);
    benchmark::DoNotOptimize(planner.BestCost());
  }
  state.counters["cycles_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kCycles, benchmark::Counter::kIsRate);
  state.counters["cells_per_tick"] = kCellsPerTick;
}
BENCHMARK(BM_PlanningTicks)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [key, value] : pe::agent::SettingValues(kAgent)) {
    benchmark::AddCustomContext(key, value);
  }
  benchmark::AddCustomContext("maps", "arena (maps/arena.yaml), random7 (seeded obstacle field)");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
