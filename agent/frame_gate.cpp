#include "agent/frame_gate.hpp"

#include <cmath>

namespace pe::agent {

const char* VerdictName(FrameVerdict v) {
  switch (v) {
    case FrameVerdict::kAccept:
      return "accept";
    case FrameVerdict::kResend:
      return "resend";
    case FrameVerdict::kStale:
      return "stale";
    case FrameVerdict::kForeign:
      return "foreign";
    case FrameVerdict::kMalformed:
      return "malformed";
  }
  return "?";
}

FrameLimits LimitsFor(double origin_x_m, double origin_y_m, double width_m, double height_m,
                      double vision_range_m, double vision_fov_deg, double tick_hz) {
  constexpr double kMarginM = 1.0;
  FrameLimits l;
  l.min_x_m = origin_x_m - kMarginM;
  l.max_x_m = origin_x_m + width_m + kMarginM;
  l.min_y_m = origin_y_m - kMarginM;
  l.max_y_m = origin_y_m + height_m + kMarginM;
  l.max_ray_m = vision_range_m * 1.001 + 0.01;
  l.max_ray_angle_rad = 0.5 * vision_fov_deg * kPi / 180.0 + 1e-3;
  l.tick_hz = tick_hz;
  return l;
}

std::string ValidateFrame(const SensorFrame& f, const std::string& robot_id, int expected_rays,
                          const FrameLimits& limits) {
  if (f.robot_id != robot_id) return "robot id '" + f.robot_id + "' is not '" + robot_id + "'";
  if (f.utime_us < 0 || f.tick < 0) return "negative utime or tick";
  if (limits.tick_hz > 0.0) {
    const double expected_us = static_cast<double>(f.tick) * 1e6 / limits.tick_hz;
    if (std::abs(static_cast<double>(f.utime_us) - expected_us) > 0.5e6 / limits.tick_hz) {
      return "utime " + std::to_string(f.utime_us) + " us is not tick " + std::to_string(f.tick) +
             " at the configured tick_hz";
    }
  }
  if (!std::isfinite(f.pose.x) || !std::isfinite(f.pose.y) || !std::isfinite(f.pose.theta)) {
    return "non-finite pose";
  }
  if (f.pose.x < limits.min_x_m || f.pose.x > limits.max_x_m || f.pose.y < limits.min_y_m ||
      f.pose.y > limits.max_y_m) {
    return "pose outside the world";
  }
  for (const RangeReading& r : f.ranges) {
    if (!std::isfinite(r.angle_rad) || !std::isfinite(r.distance_m) || !std::isfinite(r.max_m) ||
        r.distance_m < 0.0 || r.max_m <= 0.0 || r.distance_m > r.max_m * 1.001 + 0.01) {
      return "bad range reading";
    }
  }
  if (static_cast<int>(f.rays.size()) != expected_rays) {
    return "num_rays " + std::to_string(f.rays.size()) + " is not the configured " +
           std::to_string(expected_rays);
  }
  if (!std::isfinite(f.vision_range_m) || f.vision_range_m <= 0.0 ||
      f.vision_range_m > limits.max_ray_m) {
    return "bad vision range";
  }
  const int num_ids = static_cast<int>(f.robot_ids.size());
  for (const VisionRay& r : f.rays) {
    if (!std::isfinite(r.angle_rad) || !std::isfinite(r.distance_m) || r.distance_m < 0.0 ||
        r.distance_m > limits.max_ray_m) {
      return "bad ray";
    }
    if (std::abs(r.angle_rad) > limits.max_ray_angle_rad) {
      return "ray angle outside the configured field of view";
    }
    switch (r.hit) {
      case RayHit::kNothing:
      case RayHit::kObstacle:
        break;
      case RayHit::kRobot:
        if (r.robot_index < 0 || r.robot_index >= num_ids) return "ray robot index out of range";
        if (r.robot_class != RobotClass::kPursuer && r.robot_class != RobotClass::kEvader) {
          return "ray hit a robot of unknown class";
        }
        break;
      default:
        return "unknown ray hit kind";
    }
  }
  return "";
}

FrameGate::FrameGate(std::string robot_id, int expected_rays, FrameLimits limits)
    : robot_id_(std::move(robot_id)), expected_rays_(expected_rays), limits_(limits) {}

FrameVerdict FrameGate::Classify(const SensorFrame& frame) const {
  if (!ValidateFrame(frame, robot_id_, expected_rays_, limits_).empty()) {
    return FrameVerdict::kMalformed;
  }
  if (latched_ && frame.nonce != nonce_) return FrameVerdict::kForeign;
  if (latched_ && frame.tick == last_tick_) return FrameVerdict::kResend;
  if (latched_ && frame.tick < last_tick_) return FrameVerdict::kStale;
  return FrameVerdict::kAccept;
}

FrameVerdict FrameGate::Admit(const SensorFrame& frame, std::string* why) {
  const FrameVerdict v = Classify(frame);
  std::string reason;
  switch (v) {
    case FrameVerdict::kMalformed:
      reason = ValidateFrame(frame, robot_id_, expected_rays_, limits_);
      ++counters_.rejected;
      break;
    case FrameVerdict::kForeign:
      reason = "nonce " + std::to_string(frame.nonce) + " is not this episode's";
      ++counters_.foreign;
      break;
    case FrameVerdict::kResend:
      ++counters_.repeated;
      break;
    case FrameVerdict::kStale:
      reason =
          "tick " + std::to_string(frame.tick) + " is older than " + std::to_string(last_tick_);
      ++counters_.stale;
      break;
    case FrameVerdict::kAccept:
      latched_ = true;
      nonce_ = frame.nonce;
      last_tick_ = frame.tick;
      ++counters_.accepted;
      break;
  }
  if (why) *why = reason;
  return v;
}

}  // namespace pe::agent
