#pragma once
// pe_bench_chase's cells: one map, evader intent, speeds, evader, pursuer and start distance(s),
// named <map>_<intent>_p<advantage %>_<evader>_<pursuer>_d<distance in | all>, e.g.
// open_survive_p20_intelligent_ours_d150 or arena_goal_p20_intelligent_naive_dall (distances
// 100, 150 and 200 in pooled: episode seed s starts at distance index (s - 1) mod 3).

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pe::bench_chase {

struct CellSpec {
  std::string map = "arena";           // arena | open
  std::string intent = "goal";         // goal | survive
  int advantage_pct = 20;              // pursuer faster by this: 0 (30 in/s) | 20 (36 in/s)
  std::string evader = "intelligent";  // intelligent | direct | line
  std::string pursuer = "ours";        // ours | no_prediction | no_smart_seeding | naive
  std::vector<double> distances_in{100.0, 150.0, 200.0};

  std::string Name() const;
  double evader_speed_in_s() const { return 30.0; }
  double pursuer_speed_in_s() const { return 30.0 * (1.0 + advantage_pct / 100.0); }
  // The start distance of an episode seed (the same in every variant of a cell).
  double DistanceIn(long long seed) const;
  // The base scenario (maps/scenarios/...), relative to the source tree.
  std::string BaseScenario() const;
  // Agent settings and scripted policies of the variant.
  std::map<std::string, std::string> AgentOverrides() const;
  std::map<std::string, std::string> Policies() const;
};

// nullopt for a name outside the grammar.
std::optional<CellSpec> ParseCell(const std::string& name);
// Every cell the grammar names (maps x intents x speeds x evaders x pursuers x distances).
std::vector<CellSpec> AllCells();
std::vector<std::string> AllCellNames();
// The required set (11 cells).
std::vector<CellSpec> RequiredCells();

// Two cells played on the same starts that differ only in the pursuer (a is ours) or only in the
// evader (a is intelligent): their paired comparison.
struct Comparison {
  std::size_t a = 0;
  std::size_t b = 0;
};
std::vector<Comparison> Comparisons(const std::vector<CellSpec>& cells);

}  // namespace pe::bench_chase
