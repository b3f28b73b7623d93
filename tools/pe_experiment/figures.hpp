#pragma once
// The paper's figures: Fig. 5 (every episode's paths over the map) and Fig. 6 (share of time in
// each behaviour), drawn with OpenCV into PNG files.

#include <string>
#include <vector>

#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tools/pe_experiment/episode_record.hpp"
#include "tools/pe_experiment/experiment_config.hpp"

namespace pe::experiment {

// Pursuer blue dashed, evader red dashed, an X at each end, starts and the goal marked.
void DrawPathsFigure(const MapData& map, const Scenario& scenario,
                     const std::vector<EpisodeRecord>& records, const std::string& scenario_name,
                     const std::string& png_path);

// One pair of stacked bars (pursuer, evader) per scenario.
void DrawBehaviourFigure(const ExperimentConfig& config, const std::vector<EpisodeRecord>& records,
                         const std::string& png_path);

}  // namespace pe::experiment
