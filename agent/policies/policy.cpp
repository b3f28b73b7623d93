#include "agent/policies/policy.hpp"

#include "common/input_error.hpp"

namespace pe::agent {

std::string PolicyName(Policy p) {
  switch (p) {
    case Policy::kParked:
      return "parked";
    case Policy::kLine:
      return "line";
    case Policy::kCircle:
      return "circle";
  }
  return "?";
}

Policy ParsePolicy(const std::string& name, const std::string& where) {
  if (name == "parked") return Policy::kParked;
  if (name == "line") return Policy::kLine;
  if (name == "circle") return Policy::kCircle;
  throw InputError(where + ": expected parked, line or circle, got '" + name + "'");
}

WheelSpeeds CircleWheels(double radius_m, double wheel_base_m) {
  const double half = wheel_base_m / 2.0;
  return {(radius_m - half) / (radius_m + half), 1.0};
}

PolicyBehaviour::PolicyBehaviour(Policy policy, double circle_radius_m, double wheel_base_m)
    : policy_(policy) {
  switch (policy) {
    case Policy::kParked:
      wheels_ = {0.0, 0.0};
      break;
    case Policy::kLine:
      wheels_ = {1.0, 1.0};
      break;
    case Policy::kCircle:
      wheels_ = CircleWheels(circle_radius_m, wheel_base_m);
      break;
  }
}

BehaviourDecision PolicyBehaviour::Decide(const BehaviourInput&) {
  BehaviourDecision d;
  d.mode = PolicyName(policy_);
  d.open_loop = wheels_;
  d.avoid_obstacles = policy_ != Policy::kParked;
  return d;
}

}  // namespace pe::agent
