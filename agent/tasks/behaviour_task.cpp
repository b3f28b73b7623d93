#include "agent/tasks/behaviour_task.hpp"

#include <cassert>

namespace pe::agent {
namespace {

// About an hour of predictions at 20 Hz: the summary stays bounded on long real-time runs.
constexpr std::size_t kMaxPredictionRecords = 72000;

}  // namespace

BehaviourTask::BehaviourTask(std::unique_ptr<Behaviour> behaviour, ModeTimer& timer)
    : behaviour_(std::move(behaviour)), timer_(timer) {
  assert(behaviour_);
  timer_.Declare(behaviour_->ModeNames());
}

void BehaviourTask::Run(AgentState& state) {
  const BehaviourInput in{
      state.now_s,      state.pose,  state.belief,         state.sightings,
      state.sees_other, state.stuck, state.target_reached, state.target_unreachable};
  state.behaviour = behaviour_->Decide(in);
  timer_.Update(state.now_s, state.behaviour.mode);
  const BehaviourDecision& d = state.behaviour;
  if (d.prediction && state.predictions.size() < kMaxPredictionRecords) {
    state.predictions.push_back({state.now_s, d.prediction_target_t_s, *d.prediction});
  }
}

}  // namespace pe::agent
