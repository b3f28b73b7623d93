#pragma once
// Scripted policies (--policy) that replace the behaviour layer for tests and baselines; sensing,
// mapping and motor control stay the same. parked: wheels zero, no avoidance. line: straight
// ahead at full speed, Algorithm 2 on, bouncing off walls (below). circle: full speed on a
// constant turn radius (counter-clockwise), Algorithm 2 on.
//
// Line bounce: with Algorithm 2 alone the robot slid along walls (the side sensors' turns align it
// with the wall) and froze in the first corner it met: there both side sensors see a wall and
// Algorithm 2 turns it left and right in turn for ever, its centre sensor holding it still. So a
// straight leg ends when Algorithm 2 has turned the robot off the leg's heading or stopped it
// (no progress for a while): the line policy then turns in place, without Algorithm 2, to the
// mirror image of the leg's heading off the obstacle surface around it (as its belief map shows
// it), and starts a new leg, as a ball bounces off a cushion.

#include <deque>
#include <optional>
#include <string>

#include "agent/behaviour.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {

enum class Policy { kParked, kLine, kCircle };

std::string PolicyName(Policy p);
// Throws InputError naming `where` for an unknown name.
Policy ParsePolicy(const std::string& name, const std::string& where);

// Wheel speeds for a counter-clockwise circle of radius_m at full speed on the outer wheel.
WheelSpeeds CircleWheels(double radius_m, double wheel_base_m);

// The outward normal of the obstacle surface around `position`: the unit mean direction away
// from the occupied cells of `belief` within probe_m (closer ones weigh more; in a corner, about
// the corner's bisector). nullopt when nothing is occupied within probe_m.
std::optional<Vec2> ObstacleNormal(const OccupancyGrid& belief, const Vec2& position,
                                   double probe_m);
// The heading (unit vector) `heading` mirrored off a surface with unit normal `normal`.
Vec2 Mirror(const Vec2& heading, const Vec2& normal);

class PolicyBehaviour : public Behaviour {
 public:
  PolicyBehaviour(Policy policy, double circle_radius_m, double wheel_base_m);
  std::vector<std::string> ModeNames() const override { return {PolicyName(policy_)}; }
  BehaviourDecision Decide(const BehaviourInput& in) override;

 private:
  BehaviourDecision Line(const BehaviourInput& in);

  Policy policy_;
  WheelSpeeds wheels_;
  // Line: positions on the current straight leg within the progress window, oldest first.
  std::deque<std::pair<double, Vec2>> leg_;
  double leg_heading_rad_ = 0.0;       // line: the heading the current leg started with
  std::optional<double> turn_to_rad_;  // line: turning in place to this heading
};

}  // namespace pe::agent
