#pragma once
// The reactive behaviour used until agent/behaviour/ plugs in, and kept as the paper's fallback:
// the evader goes to its goal; the pursuer goes to its last sighting of the other robot and walks
// at random once it has arrived there or has never seen it. A stuck robot walks at random for
// random_walk_s.

#include <optional>

#include "agent/behaviour.hpp"
#include "agent/config.hpp"

namespace pe::agent {

class SimpleBehaviour : public Behaviour {
 public:
  SimpleBehaviour(Role role, std::optional<Vec2> goal, double random_walk_s,
                  double arrive_radius_m);
  std::vector<std::string> ModeNames() const override;
  BehaviourDecision Decide(const BehaviourInput& in) override;

 private:
  Role role_;
  std::optional<Vec2> goal_;
  double random_walk_s_;
  double arrive_radius_m_;
  double random_walk_until_s_ = -1.0;
  double reached_sighting_t_s_ = -1.0;  // the sighting already visited
};

}  // namespace pe::agent
