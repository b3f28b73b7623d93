#include "tools/pe_experiment/experiment_config.hpp"

#include <filesystem>

#include "common/yaml_fields.hpp"

namespace pe::experiment {

std::map<std::string, std::string> ExperimentConfig::AgentOverrides() const {
  std::map<std::string, std::string> o = agent_settings;
  o["behaviour.prediction"] = prediction ? "true" : "false";
  o["behaviour.smart_seeding"] = smart_seeding ? "true" : "false";
  o["behaviour.flee"] = flee ? "true" : "false";
  return o;
}

ExperimentConfig LoadExperimentConfig(const std::string& path) {
  const YamlView root = YamlView::LoadFile(path);
  ExperimentConfig c;
  c.path = path;
  c.name = root.String("name", c.name);
  c.episodes = root.Int("episodes", 1, 100000, c.episodes);
  c.first_seed = root.Int("first_seed", 0, 1 << 30, static_cast<int>(c.first_seed));
  const YamlView list = root.Child("scenarios");
  if (!list.IsSequence() || list.Size() == 0) list.Fail("", "expected a non-empty list");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  for (std::size_t i = 0; i < list.Size(); ++i) {
    const YamlView s = list.Element(i);
    ScenarioEntry e;
    e.name = s.String("name");
    if (e.name.empty() ||
        e.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                 "0123456789_-") != std::string::npos) {
      s.Fail("name", "use letters, digits, '_' or '-'");
    }
    e.file = (base / s.String("file")).lexically_normal().string();
    if (!std::filesystem::exists(e.file)) s.Fail("file", "no such scenario file: " + e.file);
    e.pursuer_speed_advantage_pct = s.Double("pursuer_speed_advantage_pct", -100, 1000, 0.0);
    c.scenarios.push_back(e);
  }
  if (root.Has("behaviours")) {
    const YamlView b = root.Child("behaviours");
    c.prediction = b.Bool("prediction", true);
    c.smart_seeding = b.Bool("smart_seeding", true);
    c.flee = b.Bool("flee", true);
  }
  if (root.Has("agent_settings")) {
    const YamlView a = root.Child("agent_settings");
    if (!a.IsMap()) a.Fail("", "expected a mapping of section.key: value");
    for (const auto& kv : a.node()) {
      c.agent_settings[kv.first.as<std::string>()] = kv.second.as<std::string>();
    }
  }
  root.RejectUnknownKeys();  // agent_settings' own keys are checked as --set overrides
  return c;
}

}  // namespace pe::experiment
