#pragma once
// The experiment's tables: episodes.csv (one row per episode) and Table I (md, csv, json) with
// 95 % confidence intervals, beside the paper's own Table I.

#include <string>
#include <vector>

#include "tools/pe_experiment/episode_record.hpp"
#include "tools/pe_experiment/experiment_config.hpp"

namespace pe::experiment {

// The behaviour (mode) names seen across all episodes, per role, sorted.
std::vector<std::string> ModeNames(const std::vector<EpisodeRecord>& records, bool pursuer);
// episodes.csv's fixed mode columns: every mode of every behaviour of the role (paper and naive
// pursuer; paper and direct evader), used or not, in the behaviours' order, then any other mode
// the records hold; so that runs and shards of one experiment share one header.
std::vector<std::string> CsvModeNames(const std::vector<EpisodeRecord>& records, bool pursuer);

void WriteEpisodesCsv(const std::vector<EpisodeRecord>& records, const std::string& path);

// Writes table1.md, table1.csv and table1.json into `dir`; returns the markdown. `wall_note` says
// what the wall time is (a resumed run's or merged shards' is not one run's).
std::string WriteTable1(const ExperimentConfig& config, const std::vector<EpisodeRecord>& records,
                        const std::string& dir, double wall_time_s,
                        const std::string& wall_note = "Wall time of the whole run");

}  // namespace pe::experiment
