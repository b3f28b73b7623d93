// Every experiment shipped in maps/experiments/ loads, and so does each scenario it names.

#include <gtest/gtest.h>

#include <filesystem>

#include "common/scenario.hpp"
#include "tools/pe_experiment/experiment_config.hpp"

namespace pe::experiment {
namespace {

TEST(ShippedExperiments, EveryExperimentAndItsScenariosLoad) {
  int experiments = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(PE_SOURCE_DIR) + "/maps/experiments")) {
    if (e.path().extension() != ".yaml") continue;
    const ExperimentConfig c = LoadExperimentConfig(e.path().string());
    EXPECT_FALSE(c.scenarios.empty()) << e.path();
    for (const ScenarioEntry& s : c.scenarios) EXPECT_NO_THROW(LoadScenario(s.file)) << s.file;
    ++experiments;
  }
  EXPECT_GE(experiments, 2);  // paper.yaml and paper_arena2.yaml
}

}  // namespace
}  // namespace pe::experiment
