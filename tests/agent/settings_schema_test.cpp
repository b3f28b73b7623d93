#include "agent/settings_schema.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>

#include "common/input_error.hpp"
#include "tests/agent/config_error.hpp"
#include "tests/support/process.hpp"

namespace pe::agent {
namespace {

// The Markdown table that starts at the first line beginning with `header_start` after `heading`.
std::string DocTable(const std::string& doc, const std::string& heading,
                     const std::string& header_start) {
  const std::size_t at = doc.find("\n" + heading);
  if (at == std::string::npos) return "heading '" + heading + "' not found";
  const std::size_t begin = doc.find("\n" + header_start, at);
  if (begin == std::string::npos) return "table not found";
  std::istringstream in(doc.substr(begin + 1));
  std::string table;
  for (std::string line; std::getline(in, line) && line.rfind("|", 0) == 0;) table += line + "\n";
  return table;
}

// The settings tables of docs/DESIGN.md are the schema's, as `pe_agent --print-settings-table`
// prints them: the docs cannot drift from what the agent loads.
TEST(SettingsSchema, DesignDocumentTablesAreTheGeneratedOnes) {
  std::ifstream in(test::SourcePath("docs/DESIGN.md"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  EXPECT_EQ(DocTable(doc, "## 13. Agent settings", "| section.key |"), AgentSettingsTable())
      << "regenerate with: pe_agent --print-settings-table agent";
  EXPECT_EQ(DocTable(doc, "### 11.7 Settings", "| setting |"), PlannerSettingsTable())
      << "regenerate with: pe_agent --print-settings-table planner";
}

// The schema's defaults are what code that builds an AgentConfig{} (the launcher, in-process tools,
// benchmarks) runs with, and what the loader fills in for a minimal file.
TEST(SettingsSchema, DefaultsAreWhatTheAgentRunsWith) {
  AgentConfig defaults;
  defaults.goal = GoalConfig{};
  int checked = 0;
  for (const Setting& s : AgentSettings()) {
    if (s.required) continue;
    EXPECT_EQ(s.get(defaults), s.default_value) << s.key;
    ++checked;
  }
  EXPECT_GT(checked, 90);
  for (const planner::PlannerField& f : planner::PlannerFields()) {
    EXPECT_EQ(f.Get(planner::PlannerSettings{}), f.default_value) << f.name;
  }
  const AgentConfig loaded =
      ParseAgentConfig("robot: {id: e, role: evader}\ngoal: {x_m: 1, y_m: 2}\n", "a.yaml");
  AgentConfig expected;
  expected.robot_id = "e";
  expected.role = Role::kEvader;
  expected.goal = GoalConfig{};
  expected.goal->x_m = 1;
  expected.goal->y_m = 2;
  EXPECT_EQ(AgentConfigToYaml(loaded), AgentConfigToYaml(expected));
}

std::string Number(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

// A minimal evader configuration with `key` set to `value`.
std::string WithSetting(const std::string& key, const std::string& value) {
  YAML::Node root = YAML::Load("robot: {id: e, role: evader}\ngoal: {x_m: 1, y_m: 2}");
  std::vector<YAML::Node> path{root};
  std::string rest = key;
  for (std::size_t d = rest.find('.'); d != std::string::npos; d = rest.find('.')) {
    path.push_back(path.back()[rest.substr(0, d)]);
    rest = rest.substr(d + 1);
  }
  path.back()[rest] = value;
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

// The loader refuses a value just outside each bound of the schema's range (an open bound's own
// value too) naming the key and the range, and takes a closed bound's value.
TEST(SettingsSchema, LoaderChecksTheSchemaRanges) {
  int checked = 0;
  for (const Setting& s : AgentSettings()) {
    if (s.type != SettingType::kReal && s.type != SettingType::kInteger) continue;
    const bool integer = s.type == SettingType::kInteger;
    const SettingRange& r = s.range;
    const double below = r.min_open ? r.min : integer ? r.min - 1 : std::nextafter(r.min, -1e300);
    const double above = r.max_open ? r.max : integer ? r.max + 1 : std::nextafter(r.max, 1e300);
    for (const double bad : {below, above}) {
      std::ostringstream msg;
      msg << "a.yaml: " << s.key << ": value ";
      if (integer) {
        msg << static_cast<long long>(bad);
      } else {
        msg << bad;
      }
      msg << " is outside " << r.Text();
      EXPECT_EQ(ErrorOf(WithSetting(s.key, Number(bad))), msg.str()) << s.key;
    }
    for (const double good : {r.min, r.max}) {
      if ((good == r.min && r.min_open) || (good == r.max && r.max_open)) continue;
      // A world this large at 1 in cells is refused for its grid, not for the range.
      EXPECT_EQ(ErrorOf(WithSetting(s.key, Number(good))).find("is outside"), std::string::npos)
          << s.key << " = " << good;
    }
    ++checked;
  }
  EXPECT_GT(checked, 75);
}

// `--set` and the loader know the same keys: every schema key is printed, and only they are.
TEST(SettingsSchema, PrintedKeysAreTheSchemaKeys) {
  AgentConfig c;
  c.robot_id = "e";
  c.role = Role::kEvader;
  c.goal = GoalConfig{};
  const YAML::Node printed = YAML::Load(AgentConfigToYaml(c));
  std::size_t leaves = 0;
  const std::function<void(const YAML::Node&, const std::string&)> walk =
      [&](const YAML::Node& n, const std::string& prefix) {
        for (const auto& kv : n) {
          const std::string key = prefix + kv.first.Scalar();
          if (kv.second.IsMap()) {
            walk(kv.second, key + ".");
          } else {
            ++leaves;
            EXPECT_NE(FindSetting(key), nullptr) << key;
          }
        }
      };
  walk(printed, "");
  EXPECT_EQ(leaves, AgentSettings().size());
  EXPECT_EQ(NearestSettingKey("planner.populaton"), "planner.population");
}

// What the benchmarks print they ran with: the configuration's own values, by schema key.
TEST(SettingsSchema, BenchmarksPrintTheValuesTheyRunWith) {
  AgentConfig c;
  c.planner.settings.population = 24;
  EXPECT_EQ(SettingValuesLine(SettingValues(c)),
            "robot.length_m=0.4572 robot.base_m=0.3048 planner.population=24 "
            "planner.cycles_per_tick=25 planner.budget=cycles planner.clearance_margin_m=0.05");
  EXPECT_THROW(SettingValues(c, {"planner.populaton"}), std::invalid_argument);
}

}  // namespace
}  // namespace pe::agent
