#include "agent/tasks/simple_behaviour.hpp"

namespace pe::agent {

SimpleBehaviour::SimpleBehaviour(Role role, std::optional<Vec2> goal, double random_walk_s,
                                 double arrive_radius_m)
    : role_(role),
      goal_(std::move(goal)),
      random_walk_s_(random_walk_s),
      arrive_radius_m_(arrive_radius_m) {}

std::vector<std::string> SimpleBehaviour::ModeNames() const {
  if (role_ == Role::kEvader) return {"go_to_goal", "random_walk"};
  return {"pursue", "random_walk"};
}

BehaviourDecision SimpleBehaviour::Decide(const BehaviourInput& in) {
  BehaviourDecision d;
  if (in.stuck && in.now_s >= random_walk_until_s_)
    random_walk_until_s_ = in.now_s + random_walk_s_;
  if (in.now_s < random_walk_until_s_) {
    d.mode = "random_walk";
    d.random_walk = true;
    return d;
  }
  if (role_ == Role::kEvader) {
    d.mode = "go_to_goal";
    d.goal = goal_;
    return d;
  }
  if (!in.sightings.empty()) {
    const Sighting& last = in.sightings.back();
    if ((last.position - in.pose.position()).norm() < arrive_radius_m_) {
      reached_sighting_t_s_ = last.t_s;
    }
    if (last.t_s != reached_sighting_t_s_) {
      d.mode = "pursue";
      d.goal = last.position;
      return d;
    }
  }
  d.mode = "random_walk";
  d.random_walk = true;
  return d;
}

}  // namespace pe::agent
