#pragma once
// The blocked reflex: a bumper made of odometry. When the robot has been commanded to move for a
// few ticks and its pose has not changed, something it does not know about (a thin outline the
// vision rays slipped past, a corner behind it) holds it, and repeating the command does nothing:
// a spin pressed against a wall stood for whole stuck windows, random walks included. The reflex
// then tries other motions in turn, the opposite one first, each until the robot moves or a short
// time is up, and hands back as soon as one moved it clear.

#include "agent/hal/motor_command.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

class BlockedReflex {
 public:
  // Once per tick with this tick's pose and the command the robot wants to send; returns the
  // command to send (the wanted one, or the reflex's while it acts).
  WheelSpeeds Step(double now_s, const Pose2& pose, const WheelSpeeds& wanted);
  bool active() const { return active_; }

 private:
  static constexpr int kPrimitives = 5;
  WheelSpeeds Primitive(int k) const;

  bool have_last_ = false;
  Pose2 last_pose_;
  WheelSpeeds last_sent_;
  int still_ticks_ = 0;
  bool active_ = false;
  WheelSpeeds blocked_;  // the motion that was refused
  int primitive_ = 0;
  double primitive_until_s_ = 0.0;
  Pose2 primitive_start_;
};

}  // namespace pe::agent
