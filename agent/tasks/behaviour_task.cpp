#include "agent/tasks/behaviour_task.hpp"

#include <cassert>

namespace pe::agent {

BehaviourTask::BehaviourTask(std::unique_ptr<Behaviour> behaviour, ModeTimer& timer)
    : behaviour_(std::move(behaviour)), timer_(timer) {
  assert(behaviour_);
  timer_.Declare(behaviour_->ModeNames());
}

void BehaviourTask::Run(AgentState& state) {
  const BehaviourInput in{state.now_s,     state.pose,       state.belief,
                          state.sightings, state.sees_other, state.stuck};
  state.behaviour = behaviour_->Decide(in);
  timer_.Update(state.now_s, state.behaviour.mode);
}

}  // namespace pe::agent
