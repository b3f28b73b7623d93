// bench_visibility: Algorithm 3 (maximum visibility) on a 600 x 600 map at 1 in per cell,
// 256 seeds x 180 rays of 240 in (issue 4; issue 16's target: at most 1 ms for BM_MaxVisibility
// on the arena).
//
// Map: --map=FILE.yaml, else $PE_BENCH_MAP, else maps/arena.yaml of the source tree when it
// exists, else a seeded random 600 x 600 obstacle field (about 14 % obstacles: boxes, thin walls,
// one-pixel diagonals). The belief map is the whole true map, known (the slowest case: rays stop
// at walls, so most of them run near walls).
//
// Cases: the scoring alone on a built field (every seed scored in full), Algorithm 3 as the
// behaviours run it (seeds that cannot win are given up part way), the field build (distance
// transform), reachability + candidates (flood fill), the whole re-choose from scratch, the
// re-choose after a few new obstacle cells (incremental field update, what the pursuer does while
// mapping), the incremental update alone, and the exact 4-connected CastRay doing the same
// scoring, for comparison. BM_MaxVisibilityScalar is BM_MaxVisibility without the vector march
// (what CPUs without AVX2 run); the context's vector_march says which BM_MaxVisibility used.
//
// Seeds, rays, range and clearances are the agent's own (AgentConfig{}'s, through the pursuer's
// adapter), printed in the context.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "agent/adapters/behaviour_adapters.hpp"
#include "agent/behaviour/modes.hpp"
#include "agent/behaviour/visibility.hpp"
#include "agent/settings_schema.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

std::string g_map_name = "random600";
OccupancyGrid g_map;

OccupancyGrid RandomArena(std::uint64_t seed) {
  constexpr int kSize = 600;
  OccupancyGrid g(kSize, kSize, kIn, Vec2::Zero(), Cell::kFree);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pos(0, kSize - 1);
  const auto fill = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (g.InBounds(x, y)) g.Set(x, y, Cell::kOccupied);
      }
    }
  };
  std::uniform_int_distribution<int> box(15, 50);
  for (int i = 0; i < 45; ++i) {
    const int x = pos(rng), y = pos(rng);
    fill(x, y, x + box(rng), y + box(rng));
  }
  std::uniform_int_distribution<int> wall(40, 160);
  for (int i = 0; i < 30; ++i) {
    const int x = pos(rng), y = pos(rng);
    if (i % 2) {
      fill(x, y, x + wall(rng), y + 1);
    } else {
      fill(x, y, x + 1, y + wall(rng));
    }
  }
  for (int i = 0; i < 15; ++i) {
    const int x = pos(rng), y = pos(rng), l = wall(rng);
    for (int k = 0; k < l; ++k) {
      if (g.InBounds(x + k, y + k)) g.Set(x + k, y + k, Cell::kOccupied);
    }
  }
  return g;
}

// What the agent's pursuer explores with.
SeedSettings Settings() {
  static const SeedSettings s = agent::PursuerSettingsFor(agent::AgentConfig{}).seeds;
  return s;
}

Vec2 Start(const VisibilityField& field) {
  // The free cell nearest the lower-left corner with room for the robot.
  for (int d = 0; d < field.width() + field.height(); ++d) {
    for (int x = 0; x <= d; ++x) {
      if (field.ClearanceM(x, d - x) >= Settings().seed_clearance_m) {
        return field.CellCentre(x, d - x);
      }
    }
  }
  return Vec2(0.5, 0.5);
}

void AddContext(benchmark::State& state) {
  const SeedSettings s = Settings();
  state.counters["seeds"] = s.num_seeds;
  state.counters["rays"] = s.rays;
  state.SetLabel(g_map_name);
}

void BM_ScoreSeeds(benchmark::State& state) {
  const VisibilityField field(g_map);
  const SeedSettings s = Settings();
  const ReachableSet reach(field, Start(field), s.passage_clearance_m, s.start_radius_m);
  const SeedCandidates cands(field, reach, s.seed_clearance_m);
  std::mt19937_64 rng(1);
  const std::vector<Vec2> seeds = cands.Uniform(s.num_seeds, rng);
  const RayTable table(RayDirections(s.rays));
  for (auto _ : state) {
    double best = 0.0;
    for (const Vec2& p : seeds) best = std::max(best, field.Score(p, table, s.max_range_m));
    benchmark::DoNotOptimize(best);
  }
  AddContext(state);
  state.SetItemsProcessed(state.iterations() * s.num_seeds * s.rays);  // rays
}
BENCHMARK(BM_ScoreSeeds)->Unit(benchmark::kMillisecond);

void MaxVisibilityWith(benchmark::State& state, bool vector_march) {
  VisibilityField field(g_map);
  field.set_vector_march(vector_march);
  const SeedSettings s = Settings();
  const ReachableSet reach(field, Start(field), s.passage_clearance_m, s.start_radius_m);
  const SeedCandidates cands(field, reach, s.seed_clearance_m);
  std::mt19937_64 rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(MaxVisibility(field, cands, s, rng));
  AddContext(state);
}

void BM_MaxVisibility(benchmark::State& state) { MaxVisibilityWith(state, true); }
BENCHMARK(BM_MaxVisibility)->Unit(benchmark::kMillisecond);

void BM_MaxVisibilityScalar(benchmark::State& state) { MaxVisibilityWith(state, false); }
BENCHMARK(BM_MaxVisibilityScalar)->Unit(benchmark::kMillisecond);

void BM_FieldBuild(benchmark::State& state) {
  VisibilityField field;
  for (auto _ : state) {
    field.Build(g_map);
    benchmark::DoNotOptimize(field.fingerprint());
  }
  AddContext(state);
}
BENCHMARK(BM_FieldBuild)->Unit(benchmark::kMillisecond);

void BM_ReachabilityAndCandidates(benchmark::State& state) {
  const VisibilityField field(g_map);
  const SeedSettings s = Settings();
  const Vec2 start = Start(field);
  for (auto _ : state) {
    const ReachableSet reach(field, start, s.passage_clearance_m, s.start_radius_m);
    const SeedCandidates cands(field, reach, s.seed_clearance_m);
    benchmark::DoNotOptimize(cands.size());
  }
  AddContext(state);
}
BENCHMARK(BM_ReachabilityAndCandidates)->Unit(benchmark::kMillisecond);

void BM_FullRechoose(benchmark::State& state) {
  const SeedSettings s = Settings();
  std::mt19937_64 rng(1);
  VisibilityField field(g_map);
  const Vec2 start = Start(field);
  for (auto _ : state) {
    field.Build(g_map);
    const ReachableSet reach(field, start, s.passage_clearance_m, s.start_radius_m);
    const SeedCandidates cands(field, reach, s.seed_clearance_m);
    benchmark::DoNotOptimize(MaxVisibility(field, cands, s, rng));
  }
  AddContext(state);
}
BENCHMARK(BM_FullRechoose)->Unit(benchmark::kMillisecond);

// The re-choose as the pursuer runs it after mapping added state.range(0) obstacle cells since the
// last one (about 10 ticks of mapping at 2 Hz): the field brought up to date incrementally, the
// reachable set and candidates brought up to date by the pursuer's CandidateCache, Algorithm 3.
void BM_FullRechooseAfterNewCells(benchmark::State& state) {
  const SeedSettings s = Settings();
  const int new_cells = static_cast<int>(state.range(0));
  // The map before: the true map with new_cells obstacle cells next to free space still unseen.
  OccupancyGrid before = g_map;
  std::vector<CellIndex> edge;
  for (int iy = 1; iy + 1 < g_map.height(); ++iy) {
    for (int ix = 1; ix + 1 < g_map.width(); ++ix) {
      if (g_map.At(ix, iy) == Cell::kOccupied &&
          (g_map.At(ix + 1, iy) != Cell::kOccupied || g_map.At(ix - 1, iy) != Cell::kOccupied ||
           g_map.At(ix, iy + 1) != Cell::kOccupied || g_map.At(ix, iy - 1) != Cell::kOccupied)) {
        edge.push_back({ix, iy});
      }
    }
  }
  std::mt19937_64 pick(7);
  std::shuffle(edge.begin(), edge.end(), pick);
  for (int i = 0; i < new_cells && i < static_cast<int>(edge.size()); ++i) {
    before.Set(edge[static_cast<std::size_t>(i)].x, edge[static_cast<std::size_t>(i)].y,
               Cell::kFree);
  }
  const VisibilityField base(before);
  const Vec2 start = Start(base);
  std::mt19937_64 rng(1);
  VisibilityField field = base;
  CandidateCache primed;
  primed.Update(field, start, s);
  int in_place = 0;
  for (auto _ : state) {
    state.PauseTiming();
    field = base;
    CandidateCache cache = primed;
    state.ResumeTiming();
    field.Update(g_map);
    const SeedCandidates& cands = cache.Update(field, start, s);
    benchmark::DoNotOptimize(MaxVisibility(field, cands, s, rng));
    in_place += cache.shrunk();
  }
  AddContext(state);
  state.counters["new_cells"] = new_cells;
  // Share of re-chooses whose candidates were brought up to date in place (not refilled).
  state.counters["in_place"] = benchmark::Counter(in_place, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_FullRechooseAfterNewCells)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// The field brought up to date after state.range(0) new obstacle cells (part of the above).
void BM_FieldUpdateAfterNewCells(benchmark::State& state) {
  const int new_cells = static_cast<int>(state.range(0));
  OccupancyGrid before = g_map;
  std::mt19937_64 pick(7);
  std::vector<CellIndex> occupied;
  for (int iy = 0; iy < g_map.height(); ++iy) {
    for (int ix = 0; ix < g_map.width(); ++ix) {
      if (g_map.At(ix, iy) == Cell::kOccupied) occupied.push_back({ix, iy});
    }
  }
  std::shuffle(occupied.begin(), occupied.end(), pick);
  for (int i = 0; i < new_cells && i < static_cast<int>(occupied.size()); ++i) {
    before.Set(occupied[static_cast<std::size_t>(i)].x, occupied[static_cast<std::size_t>(i)].y,
               Cell::kFree);
  }
  const VisibilityField base(before);
  VisibilityField field;
  for (auto _ : state) {
    state.PauseTiming();
    field = base;
    state.ResumeTiming();
    benchmark::DoNotOptimize(field.Update(g_map));
  }
  AddContext(state);
  state.counters["new_cells"] = new_cells;
}
BENCHMARK(BM_FieldUpdateAfterNewCells)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_ScoreSeedsExactCastRay(benchmark::State& state) {
  const VisibilityField field(g_map);
  const SeedSettings s = Settings();
  const ReachableSet reach(field, Start(field), s.passage_clearance_m, s.start_radius_m);
  const SeedCandidates cands(field, reach, s.seed_clearance_m);
  std::mt19937_64 rng(1);
  const std::vector<Vec2> seeds = cands.Uniform(s.num_seeds, rng);
  for (auto _ : state) {
    double best = 0.0;
    for (const Vec2& p : seeds) {
      best = std::max(best, VisibilityScore(g_map, p, s.rays, s.max_range_m));
    }
    benchmark::DoNotOptimize(best);
  }
  AddContext(state);
}
BENCHMARK(BM_ScoreSeedsExactCastRay)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pe::behaviour

int main(int argc, char** argv) {
  using namespace pe::behaviour;
  std::string map_path;
  // Our own flag first; the rest goes to Google Benchmark.
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--map=", 0) == 0) {
      map_path = a.substr(6);
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (map_path.empty() && std::getenv("PE_BENCH_MAP")) map_path = std::getenv("PE_BENCH_MAP");
  const std::string arena = std::string(PE_SOURCE_DIR) + "/maps/arena.yaml";
  if (map_path.empty() && std::filesystem::exists(arena)) map_path = arena;
  try {
    if (map_path.empty()) {
      g_map = RandomArena(2024);
    } else {
      g_map = pe::LoadMap(map_path).grid;
      g_map_name = map_path;
    }
  } catch (const pe::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return pe::kExitBadInput;
  }
  std::size_t occupied = 0;
  for (const pe::Cell c : g_map.cells()) occupied += c == pe::Cell::kOccupied;
  const pe::behaviour::SeedSettings s = Settings();
  for (const auto& [key, value] : pe::agent::SettingValues(
           pe::agent::AgentConfig{}, {"robot.length_m", "robot.base_m", "behaviour.explore_seeds",
                                      "behaviour.seed_rays", "behaviour.seed_range_m"})) {
    benchmark::AddCustomContext(key, value);
  }
  benchmark::AddCustomContext("seed_clearance_m", std::to_string(s.seed_clearance_m));
  benchmark::AddCustomContext("passage_clearance_m", std::to_string(s.passage_clearance_m));
  benchmark::AddCustomContext("vector_march", VectorMarchAvailable() ? "avx2" : "none");
  benchmark::AddCustomContext("map", g_map_name);
  benchmark::AddCustomContext("map_cells",
                              std::to_string(g_map.width()) + "x" + std::to_string(g_map.height()));
  benchmark::AddCustomContext("obstacle_share",
                              std::to_string(static_cast<double>(occupied) / g_map.cells().size()));
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
