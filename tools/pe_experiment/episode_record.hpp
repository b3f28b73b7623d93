#pragma once
// One played episode as the experiment keeps it: the launcher's result, the ground-truth paths
// (pe_sim --truth-out) and each agent's own account (pe_agent --summary-out: time per behaviour,
// first sighting, predictions).

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/geometry.hpp"

namespace pe::experiment {

struct TimedPoint {
  double t_s = 0.0;
  Vec2 p = Vec2::Zero();
  double theta_rad = 0.0;  // heading (truth paths; not journaled)
};

struct AgentAccount {
  std::map<std::string, double> mode_time_s;
  double first_sighting_s = -1.0;  // -1: never saw the other robot
  struct Prediction {
    double t_s = 0.0;         // when it was made
    double target_t_s = 0.0;  // when the evader should be there
    Vec2 p = Vec2::Zero();
  };
  std::vector<Prediction> predictions;
  int stuck_firings = 0;                           // the stuck detector's firings
  std::vector<std::pair<double, double>> holds_s;  // declared holds [from, to], sensor time
};

// How a robot moved, from ground truth (#14): stalled time (common/stall_meter.hpp, declared
// holds left out), ticks whose last substep was refused, and ticks seen.
struct MotionFigures {
  double stalled_s = 0.0;
  double stalled_turning_s = 0.0;  // of which windows that turned the robot round (120 deg+)
  int blocked_ticks = 0;
  int ticks = 0;
};

struct EpisodeRecord {
  std::string scenario;
  int scenario_index = 0;
  std::int64_t seed = 0;
  std::string outcome;  // pursuer_won | evader_won | timeout | aborted | failed
  std::string reason;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double evader_goal_distance_in = 0.0;
  double pursuer_evader_distance_in = 0.0;
  std::vector<TimedPoint> pursuer_path;
  std::vector<TimedPoint> evader_path;
  std::vector<bool> pursuer_blocked;  // per truth row, when truth.csv has the column
  std::vector<bool> evader_blocked;
  MotionFigures pursuer_motion;  // filled by ComputeMotion
  MotionFigures evader_motion;
  AgentAccount pursuer;
  AgentAccount evader;

  // Mean distance between each prediction and where the evader really was at its target time
  // [in]; NaN when the pursuer made no prediction that the episode lived to check.
  double MeanPredictionErrorIn() const;
};

// Fills pursuer_motion and evader_motion from the paths, the blocked flags and each agent's holds;
// top speeds are the robots' maximum wheel speeds [m/s].
void ComputeMotion(double pursuer_top_speed_mps, double evader_top_speed_mps,
                   EpisodeRecord& record);
// Reads pe_sim's truth CSV: pursuer and evader paths (the first robot of each role).
void ReadTruthCsv(const std::string& path, const std::string& pursuer_id,
                  const std::string& evader_id, EpisodeRecord& record);
// Reads a pe_agent summary JSON; a missing file leaves the account empty.
AgentAccount ReadAgentSummary(const std::string& path);

}  // namespace pe::experiment
