#include "tools/pe_bench_chase/cells.hpp"

#include <cmath>
#include <sstream>

namespace pe::bench_chase {
namespace {

const std::vector<std::string> kMaps = {"arena", "open"};
const std::vector<std::string> kIntents = {"goal", "survive"};
const std::vector<int> kAdvantages = {0, 20};
const std::vector<std::string> kEvaders = {"intelligent", "direct", "line"};
const std::vector<std::string> kPursuers = {"ours", "no_prediction", "no_smart_seeding", "naive"};
const std::vector<std::string> kDistances = {"100", "150", "200", "all"};

bool SameStarts(const CellSpec& a, const CellSpec& b) {
  return a.map == b.map && a.intent == b.intent && a.advantage_pct == b.advantage_pct &&
         a.distances_in == b.distances_in;
}

}  // namespace

std::string CellSpec::Name() const {
  std::ostringstream n;
  n << map << "_" << intent << "_p" << advantage_pct << "_" << evader << "_" << pursuer << "_d";
  if (distances_in.size() == 1) {
    n << std::lround(distances_in[0]);
  } else {
    n << "all";
  }
  return n.str();
}

double CellSpec::DistanceIn(long long seed) const {
  const long long n = static_cast<long long>(distances_in.size());
  return distances_in[static_cast<std::size_t>((((seed - 1) % n) + n) % n)];
}

std::string CellSpec::BaseScenario() const {
  return map == "open" ? "maps/scenarios/open.yaml" : "maps/scenarios/arena_0pct.yaml";
}

std::map<std::string, std::string> CellSpec::AgentOverrides() const {
  std::map<std::string, std::string> o;
  if (pursuer == "no_prediction") o["behaviour.prediction"] = "false";
  if (pursuer == "no_smart_seeding") o["behaviour.smart_seeding"] = "false";
  if (pursuer == "naive") o["behaviour.pursuer_kind"] = "naive";
  if (evader == "direct") o["behaviour.evader_kind"] = "direct";
  return o;
}

std::map<std::string, std::string> CellSpec::Policies() const {
  if (evader == "line") return {{"evader", "line"}};
  return {};
}

std::vector<CellSpec> AllCells() {
  std::vector<CellSpec> cells;
  for (const std::string& m : kMaps) {
    for (const std::string& i : kIntents) {
      for (const int a : kAdvantages) {
        for (const std::string& e : kEvaders) {
          for (const std::string& p : kPursuers) {
            for (const std::string& d : kDistances) {
              CellSpec c{m, i, a, e, p};
              if (d != "all") c.distances_in = {std::stod(d)};
              cells.push_back(c);
            }
          }
        }
      }
    }
  }
  return cells;
}

std::optional<CellSpec> ParseCell(const std::string& name) {
  // Pursuer names hold underscores: match whole names rather than split.
  for (const CellSpec& c : AllCells()) {
    if (c.Name() == name) return c;
  }
  return std::nullopt;
}

std::vector<std::string> AllCellNames() {
  std::vector<std::string> names;
  for (const CellSpec& c : AllCells()) names.push_back(c.Name());
  return names;
}

std::vector<CellSpec> RequiredCells() {
  std::vector<CellSpec> cells;
  cells.push_back({"open", "survive", 20, "intelligent", "ours", {150.0}});
  for (const std::string& intent : kIntents) {
    for (const std::string& p : kPursuers) cells.push_back({"arena", intent, 20, "intelligent", p});
  }
  cells.push_back({"arena", "survive", 0, "intelligent", "ours"});
  cells.push_back({"arena", "survive", 0, "direct", "ours"});
  return cells;
}

std::vector<Comparison> Comparisons(const std::vector<CellSpec>& cells) {
  std::vector<Comparison> out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const CellSpec& a = cells[i];
      const CellSpec& b = cells[j];
      if (i == j || !SameStarts(a, b)) continue;
      const bool pursuers = a.evader == b.evader && a.pursuer == "ours" && b.pursuer != "ours";
      const bool evaders =
          a.pursuer == b.pursuer && a.evader == "intelligent" && b.evader != "intelligent";
      if (pursuers || evaders) out.push_back({i, j});
    }
  }
  return out;
}

}  // namespace pe::bench_chase
