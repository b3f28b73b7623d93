#pragma once
// The behaviour seam: a behaviour layer (agent/behaviour/ provides the paper's pursuer and evader)
// maps what the agent knows to a mode and a goal. BehaviourTask runs it and accounts mode time.

#include <string>
#include <vector>

#include "agent/state.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {

struct BehaviourInput {
  double now_s = 0.0;
  Pose2 pose;
  const OccupancyGrid& belief;
  const std::vector<Sighting>& sightings;  // history, oldest first
  bool sees_other = false;                 // in sight in this frame
  bool stuck = false;                      // no progress while trying to move
  bool target_reached = false;             // the planner: within arrival radius of the goal
  bool target_unreachable = false;         // the planner: no feasible path to the goal
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  // Every mode name Decide() can return, so that telemetry lists them from the start.
  virtual std::vector<std::string> ModeNames() const = 0;
  virtual BehaviourDecision Decide(const BehaviourInput& in) = 0;
};

}  // namespace pe::agent
