#pragma once
// An experiment: scenarios x episodes, and which behaviours are on. The one place for its settings:
//
//   name: paper                      free text, used in the report
//   episodes: 50                     per scenario, 1..100000, default 50
//   first_seed: 1                    seed of episode 0; episode i uses first_seed + i, 0..2^62
//   scenarios:                       required list, at least one
//     - name: scen1_0pct             required, letters, digits, '_' or '-' (file names use it)
//       file: ../scenarios/arena_0pct.yaml   required, relative to this file
//       pursuer_speed_advantage_pct: 0       for the table, -100..1000, default 0
//   behaviours:                      all default true; false is an ablation
//     prediction: true               the pursuer's motion prediction (Algorithm 4)
//     smart_seeding: true            the pursuer's seeding around the last sighting
//     flee: true                     the evader's flee mode
//   agent_settings: {}               further agent overrides, "section.key": value

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pe::experiment {

struct ScenarioEntry {
  std::string name;
  std::string file;  // resolved path
  double pursuer_speed_advantage_pct = 0.0;
};

struct ExperimentConfig {
  std::string path;
  std::string name = "experiment";
  int episodes = 50;
  std::int64_t first_seed = 1;
  std::vector<ScenarioEntry> scenarios;
  bool prediction = true;
  bool smart_seeding = true;
  bool flee = true;
  std::map<std::string, std::string> agent_settings;

  // The agent overrides that the behaviour switches and agent_settings amount to.
  std::map<std::string, std::string> AgentOverrides() const;
};

// Throws InputError naming the file and field.
ExperimentConfig LoadExperimentConfig(const std::string& path);

}  // namespace pe::experiment
