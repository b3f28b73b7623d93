// pe_bench_paths: the paper's Fig. 1 claim measured. On each map (the arena and a fixed list of
// seeded random obstacle fields), for fixed start/goal pairs, compares after a fixed budget of
// planning cycles the evolutionary planner's best path length with 8-connected A* and with the
// visibility-graph optimum, all on the same grid inflated by half the robot's base (plus the
// planner's margin). The planner's population starts random: it is never seeded from A* or the
// optimum. The planner and the robot are the agent's own (AgentConfig{}'s settings, as
// PlannerTask builds them), printed first. Prints a table and, as the last line, a JSON summary.
//
//   pe_bench_paths [--cycles N] [--population N] [--seed N] [--arena maps/arena.yaml]
//                  [--random-maps N] [--dump-dir DIR]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "agent/config.hpp"
#include "agent/planner/obstacle_field.hpp"
#include "agent/planner/planner.hpp"
#include "agent/settings_schema.hpp"
#include "agent/tasks/planner_task.hpp"
#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "tools/pe_bench_paths/reference_paths.hpp"

namespace {

using pe::Vec2;
using namespace pe::planner;

struct Pair {
  const char* name;
  pe::Pose2 start;
  Vec2 goal;
};

// The paper's layout (Table I): starts in the two bottom corners, the goal top left; plus the
// long diagonal the other way. Metres, snapped to cell centres below.
const std::vector<Pair> kPairs = {
    {"evader", {14.24, 1.0, pe::kPi / 2}, Vec2(1.0, 14.24)},
    {"pursuer", {1.0, 1.0, pe::kPi / 2}, Vec2(1.0, 14.24)},
    {"diagonal", {1.0, 1.0, pe::kPi / 2}, Vec2(14.24, 14.24)},
};

struct Row {
  std::string map, pair;
  double astar_m = 0, optimal_m = 0, ours_m = 0;
  bool ours_feasible = false;
  double plan_s = 0;
};

// A picture of one run for eyes (PPM, 1 pixel per cell, y up): obstacles black, the inflated band
// grey, the other paths of the population light blue, the optimum green, our best red.
void DumpRun(const std::string& file, const ClearanceMap& map, const Planner& planner,
             const std::vector<Vec2>& optimum) {
  const int w = map.width(), h = map.height();
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3, 255);
  const auto put = [&](int x, int y, unsigned char r, unsigned char g, unsigned char b) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    const std::size_t i = (static_cast<std::size_t>(h - 1 - y) * w + x) * 3;
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (map.Occupied(x, y)) {
        put(x, y, 0, 0, 0);
      } else if (map.BandBlocked(x, y)) {
        put(x, y, 200, 200, 200);
      }
    }
  }
  const auto line = [&](const Vec2& a, const Vec2& b, unsigned char r, unsigned char g,
                        unsigned char bl) {
    const int n = 2 + static_cast<int>((b - a).norm() / map.resolution_m() * 2);
    for (int i = 0; i <= n; ++i) {
      const pe::CellIndex c = map.WorldToCell(a + (b - a) * (static_cast<double>(i) / n));
      put(c.x, c.y, r, g, bl);
    }
  };
  for (const Path& p : planner.population()) {
    for (int i = 0; i + 1 < p.size; ++i) line(p.knots[i], p.knots[i + 1], 150, 180, 255);
  }
  for (std::size_t i = 0; i + 1 < optimum.size(); ++i) line(optimum[i], optimum[i + 1], 0, 170, 0);
  const Path& best = planner.Best();
  for (int i = 0; i + 1 < best.size; ++i) line(best.knots[i], best.knots[i + 1], 230, 0, 0);
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw pe::InputError("--dump-dir: cannot write " + file);
  std::fprintf(f, "P6\n%d %d\n255\n", w, h);
  std::fwrite(rgb.data(), 1, rgb.size(), f);
  std::fclose(f);
}

pe::CellIndex Snap(const pe::OccupancyGrid& g, const Vec2& p) { return g.WorldToCell(p); }

double BandInches(const pe::TriangleShape& robot, const PlannerSettings& s) {
  return FootprintRadii::For(robot, s.clearance_margin_m).band_m / pe::kMetresPerInch;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pe_bench_paths: planner path length vs 8-connected A* and the optimum"};
  // The agent's own settings; --population changes only the population.
  pe::agent::AgentConfig agent;
  int cycles = 20000;
  int population = agent.planner.settings.population;
  std::uint64_t seed = 1;
  int random_maps = 6;
  std::string arena = std::string(PE_SOURCE_DIR) + "/maps/arena.yaml";
  app.add_option("--cycles", cycles, "planning cycles per run (the budget)")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  app.add_option("--population", population, "paths in the population")
      ->check(CLI::Range(2, 256))
      ->capture_default_str();
  app.add_option("--seed", seed, "planner seed")->check(pe::SeedCheck())->capture_default_str();
  app.add_option("--random-maps", random_maps, "seeded random obstacle fields (seeds 1..N)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  bool op_stats = false;
  app.add_flag("--op-stats", op_stats, "print each run's operator uses and improvements");
  std::string dump_dir;
  app.add_option("--dump-dir", dump_dir, "write a PPM picture of every run into this folder");
  app.add_option("--arena", arena, "arena map YAML ('' to skip)")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pe_bench_paths: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
  try {
    struct NamedMap {
      std::string name;
      pe::OccupancyGrid grid;
    };
    std::vector<NamedMap> maps;
    if (!arena.empty()) maps.push_back({"arena", pe::LoadMap(arena).grid});
    for (int s = 1; s <= random_maps; ++s) {
      ObstacleFieldSpec spec;
      for (const Pair& p : kPairs) {
        spec.keep_clear.push_back(p.start.position());
        spec.keep_clear.push_back(p.goal);
      }
      maps.push_back({"random" + std::to_string(s), MakeObstacleField(spec, s)});
    }
    agent.planner.settings.population = population;
    const PlannerSettings settings = pe::agent::PlannerSettingsFor(agent);
    const pe::TriangleShape robot = agent.footprint;
    std::string map_names;
    for (const NamedMap& m : maps) map_names += (map_names.empty() ? "" : ",") + m.name;
    std::printf("# agent settings: %s; budget %d cycles per run; maps %s\n",
                pe::agent::SettingValuesLine(pe::agent::SettingValues(agent)).c_str(), cycles,
                map_names.c_str());
    std::vector<Row> rows;
    int unreachable = 0;
    std::printf("%-9s %-9s %10s %10s %10s %8s %8s %6s %9s\n", "map", "pair", "A*[in]", "optimal",
                "ours", "ours/opt", "ours/A*", "feas", "budget");
    for (const NamedMap& m : maps) {
      for (const Pair& pr : kPairs) {
        Planner planner(settings, robot, seed);
        const pe::CellIndex sc = Snap(m.grid, pr.start.position());
        const pe::CellIndex gc = Snap(m.grid, pr.goal);
        const Vec2 s = m.grid.CellCenter(sc), g = m.grid.CellCenter(gc);
        planner.SetStart({s.x(), s.y(), pr.start.theta});
        planner.SetGoal(g);
        const auto t0 = std::chrono::steady_clock::now();
        planner.RunCycles(m.grid, cycles);
        const double plan_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (op_stats) {
          const PlannerStats st = planner.stats();
          std::printf("#   ops:");
          for (int k = 0; k < kOpCount; ++k) {
            std::printf(" %s %llu/%llu", OpName(static_cast<Op>(k)),
                        static_cast<unsigned long long>(st.op_improvements[k]),
                        static_cast<unsigned long long>(st.op_uses[k]));
          }
          std::printf("; niche %llu, novel %llu\n",
                      static_cast<unsigned long long>(st.niche_replacements),
                      static_cast<unsigned long long>(st.novel_replacements));
        }
        // The references use the planner's own inflated grid and line-of-sight test.
        const auto astar = AStar8(planner.clearance(), sc, gc);
        const auto opt = VisibilityGraphShortest(planner.clearance(), planner.checker(), sc, gc);
        constexpr double kIn = pe::kMetresPerInch;
        if (!dump_dir.empty()) {
          DumpRun(dump_dir + "/" + m.name + "_" + pr.name + ".ppm", planner.clearance(), planner,
                  opt ? opt->points : std::vector<Vec2>{});
        }
        if (!astar || !opt) {
          ++unreachable;
          std::printf("%-9s %-9s %10s %10s %10.1f %8s %8s %6d %9d\n", m.name.c_str(), pr.name,
                      "none", "none", planner.Best().length_m / kIn, "-", "-",
                      planner.BestFeasible() ? 1 : 0, cycles);
          continue;
        }
        Row r{m.name,
              pr.name,
              astar->length_m,
              opt->length_m,
              planner.Best().length_m,
              planner.BestFeasible(),
              plan_s};
        rows.push_back(r);
        std::printf("%-9s %-9s %10.1f %10.1f %10.1f %7.2f%% %8.4f %6d %9d\n", m.name.c_str(),
                    pr.name, r.astar_m / kIn, r.optimal_m / kIn, r.ours_m / kIn,
                    100.0 * (r.ours_m / r.optimal_m - 1.0), r.ours_m / r.astar_m,
                    r.ours_feasible ? 1 : 0, cycles);
      }
    }
    // Worst over the runs that ended feasible; a run that ended infeasible fails the target on its
    // own and is counted apart.
    double worst = 0.0, sum_ratio = 0.0, sum_plan_s = 0.0;
    int infeasible = 0;
    for (const Row& r : rows) {
      if (r.ours_feasible) worst = std::max(worst, 100.0 * (r.ours_m / r.optimal_m - 1.0));
      sum_ratio += r.ours_m / r.astar_m;
      sum_plan_s += r.plan_s;
      infeasible += !r.ours_feasible;
    }
    const double mean_ratio = rows.empty() ? 0.0 : sum_ratio / rows.size();
    const bool target_met = !rows.empty() && infeasible == 0 && worst <= 3.0 && mean_ratio < 1.0;
    std::printf(
        "# budget %d cycles, population %d, planner seed %llu; reference inflation: band "
        "%.2f in; %d runs, %d infeasible, %d unreachable; mean planning time %.3f s\n",
        cycles, population, static_cast<unsigned long long>(seed), BandInches(robot, settings),
        static_cast<int>(rows.size()), infeasible, unreachable,
        rows.empty() ? 0.0 : sum_plan_s / rows.size());
    std::ostringstream maps_json;
    for (std::size_t i = 0; i < maps.size(); ++i) {
      maps_json << (i ? "," : "") << '"' << maps[i].name << '"';
    }
    std::printf(
        "{\"worst_over_optimal_pct\": %.3f, \"mean_ours_over_astar\": %.4f, \"runs\": %d, "
        "\"infeasible\": %d, \"unreachable\": %d, \"target_met\": %s, \"maps\": [%s], \"pairs\": "
        "[\"evader\",\"pursuer\",\"diagonal\"], \"budget_cycles\": %d, \"population\": %d, "
        "\"seed\": %llu, \"inflation_in\": %.3f, \"reference\": \"visibility graph over convex "
        "corner cells\"}\n",
        worst, mean_ratio, static_cast<int>(rows.size()), infeasible, unreachable,
        target_met ? "true" : "false", maps_json.str().c_str(), cycles, population,
        static_cast<unsigned long long>(seed), BandInches(robot, settings));
    return 0;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_bench_paths: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
}
