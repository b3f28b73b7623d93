#pragma once
// Scripted policies (--policy) that replace the behaviour layer for tests and baselines; sensing,
// mapping and motor control stay the same. parked: wheels zero, no avoidance. line: straight
// ahead at full speed, Algorithm 2 on. circle: full speed on a constant turn radius
// (counter-clockwise), Algorithm 2 on.

#include <optional>
#include <string>

#include "agent/behaviour.hpp"

namespace pe::agent {

enum class Policy { kParked, kLine, kCircle };

std::string PolicyName(Policy p);
// Throws InputError naming `where` for an unknown name.
Policy ParsePolicy(const std::string& name, const std::string& where);

// Wheel speeds for a counter-clockwise circle of radius_m at full speed on the outer wheel.
WheelSpeeds CircleWheels(double radius_m, double wheel_base_m);

class PolicyBehaviour : public Behaviour {
 public:
  PolicyBehaviour(Policy policy, double circle_radius_m, double wheel_base_m);
  std::vector<std::string> ModeNames() const override { return {PolicyName(policy_)}; }
  BehaviourDecision Decide(const BehaviourInput& in) override;

 private:
  Policy policy_;
  WheelSpeeds wheels_;
};

}  // namespace pe::agent
