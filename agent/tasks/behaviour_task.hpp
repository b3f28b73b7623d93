#pragma once
// Behaviour: runs the behaviour layer (the mode/goal seam) and accounts the time in each mode.

#include <memory>

#include "agent/behaviour.hpp"
#include "agent/mode_timer.hpp"
#include "agent/task.hpp"

namespace pe::agent {

class BehaviourTask : public Task {
 public:
  // `timer` is shared with telemetry and outlives the task.
  BehaviourTask(std::unique_ptr<Behaviour> behaviour, ModeTimer& timer);
  std::string Name() const override { return "behaviour"; }
  void Run(AgentState& state) override;

 private:
  std::unique_ptr<Behaviour> behaviour_;
  ModeTimer& timer_;
};

}  // namespace pe::agent
