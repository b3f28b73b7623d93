#pragma once
// A firmware task: one job, run by the Scheduler at its own period on the sensor clock. Tasks
// talk only through the AgentState blackboard, in the scheduler's fixed order.

#include <string>

namespace pe::agent {

struct AgentState;

class Task {
 public:
  virtual ~Task() = default;
  virtual std::string Name() const = 0;
  // Runs once; state.now_s is the sensor time of the frame being handled.
  virtual void Run(AgentState& state) = 0;
};

}  // namespace pe::agent
