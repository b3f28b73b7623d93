#pragma once
// The agent's settings schema: one definition per setting (key, unit, range, default, meaning).
// The configuration loader takes its ranges and defaults from it, the printer (--print-config)
// its keys and order, `--set` its key names, and `pe_agent --print-settings-table` prints it as
// the tables of docs/DESIGN.md sections 13 (agent) and 11.7 (planner), which a test keeps equal.
// The planner library's own settings are defined in its table (agent/planner/settings.hpp, as the
// planner validates them without knowing the agent) and joined here as planner.<name>.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "agent/config.hpp"

namespace pe::agent {

enum class SettingType {
  kReal,     // double
  kInteger,  // int
  kFlag,     // bool
  kChoice,   // one of `choices` (an enum, in its declaration order)
  kText,     // non-empty string (robot.id)
  kSeed,     // unsigned 64-bit integer
};

// A setting's value: number (kReal, kInteger), flag, choice name or text, seed.
using SettingValue = std::variant<double, bool, std::string, std::uint64_t>;

struct SettingRange {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;  // the range excludes min
  bool max_open = false;  // the range excludes max
  bool Contains(double v) const;
  std::string Text() const;  // "(0, 5]"
};

struct Setting {
  std::string key;     // "section.key"; "sensors.range_left.max_m" lies in a nested map
  std::string symbol;  // the paper's name ("C_w"), or ""
  std::string unit;    // "m", "Hz", ...; "" for a pure number
  SettingType type = SettingType::kReal;
  SettingRange range;                // kReal, kInteger
  std::vector<std::string> choices;  // kChoice
  bool required = false;             // no default: the file must give it
  SettingValue default_value;
  std::string default_note;  // docs: follows the default ("(18 in)"); replaces it when required
  std::string range_note;    // docs: follows the range ("≤ 20000 cells a side")
  std::string meaning;
  bool planner_library = false;  // from planner::PlannerFields() (docs section 11.7)
  std::function<SettingValue(const AgentConfig&)> get;
  std::function<void(AgentConfig&, const SettingValue&)> set;

  std::string Section() const;  // "planner"; "seed" for the top-level seed
  std::string Leaf() const;     // "max_m" of "sensors.range_left.max_m"
};

// Every setting, in the order the configuration file is printed.
std::span<const Setting> AgentSettings();
// The setting of `key`, or nullptr.
const Setting* FindSetting(const std::string& key);
// The known key nearest to `key` (for "did you mean").
std::string NearestSettingKey(const std::string& key);

// What a benchmark prints that it ran with: the values of `keys` in `c` as the settings table
// writes them. kBenchmarkKeys: the robot's size and the planner's population, cycles, budget and
// margin, which every planning benchmark shares.
using SettingPairs = std::vector<std::pair<std::string, std::string>>;
inline const std::vector<std::string> kBenchmarkKeys = {
    "robot.length_m",          "robot.base_m",   "planner.population",
    "planner.cycles_per_tick", "planner.budget", "planner.clearance_margin_m"};
// Throws std::invalid_argument for a key the schema does not know.
SettingPairs SettingValues(const AgentConfig& c,
                           const std::vector<std::string>& keys = kBenchmarkKeys);
// "key=value key=value ...".
std::string SettingValuesLine(const SettingPairs& pairs);

// The Markdown tables of docs/DESIGN.md: section 13 (the agent's settings, the planner library's
// in one row) and section 11.7 (the planner library's).
std::string AgentSettingsTable();
std::string PlannerSettingsTable();

}  // namespace pe::agent
