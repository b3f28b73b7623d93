#include "agent/firmware.hpp"

#include <cmath>

#include "agent/tasks/behaviour_task.hpp"
#include "agent/tasks/mapping_task.hpp"
#include "agent/tasks/motor_control_task.hpp"
#include "agent/tasks/sensing_task.hpp"
#include "agent/tasks/simple_behaviour.hpp"
#include "agent/tasks/telemetry_task.hpp"

namespace pe::agent {
namespace {

OccupancyGrid EmptyBelief(const WorldConfig& w) {
  const int width = std::max(1, static_cast<int>(std::lround(w.width_m / w.resolution_m)));
  const int height = std::max(1, static_cast<int>(std::lround(w.height_m / w.resolution_m)));
  return OccupancyGrid(width, height, w.resolution_m, Vec2(w.origin_x_m, w.origin_y_m),
                       Cell::kUnknown);
}

std::unique_ptr<Behaviour> MakeBehaviour(const AgentConfig& c, std::optional<Policy> policy,
                                         std::unique_ptr<Behaviour> plugged) {
  if (policy) {
    return std::make_unique<PolicyBehaviour>(*policy, c.control.circle_radius_m,
                                             c.footprint.base_m);
  }
  if (plugged) return plugged;
  std::optional<Vec2> goal;
  double arrive_m = 12.0 * kMetresPerInch;
  if (c.goal) {
    goal = Vec2(c.goal->x_m, c.goal->y_m);
    arrive_m = c.goal->radius_m;
  }
  return std::make_unique<SimpleBehaviour>(c.role, goal, c.control.random_walk_s, arrive_m);
}

}  // namespace

Firmware::Firmware(const AgentConfig& config, std::optional<Policy> policy, FirmwareParts parts,
                   MonotonicClockUs clock)
    : config_(config),
      gate_(config.robot_id, config.vision.rays,
            LimitsFor(config.world.origin_x_m, config.world.origin_y_m, config.world.width_m,
                      config.world.height_m, config.vision.range_m, config.vision.fov_deg,
                      config.timing.tick_hz)),
      scheduler_(std::move(clock)),
      motion_(config.max_wheel_speed_mps, config.control.stuck_window_s) {
  state_.belief = EmptyBelief(config_.world);
  const TimingConfig& t = config_.timing;
  // Other robots are assumed to share our footprint (the scenario's robots do).
  // React: what the command of this frame needs (the reactive layer reads this frame's range
  // sensors). Deliberate: map, behaviour and planner, whose results steer from the next frame on.
  scheduler_.Add(std::make_unique<SensingTask>(config_.footprint), 1.0 / t.sensing_hz);
  scheduler_.Add(std::make_unique<MotorControlTask>(config_, 1.0 / t.motor_hz), 1.0 / t.motor_hz);
  scheduler_.Add(std::make_unique<MappingTask>(config_.footprint), 1.0 / t.mapping_hz,
                 Phase::kDeliberate);
  scheduler_.Add(std::make_unique<BehaviourTask>(
                     MakeBehaviour(config_, policy, std::move(parts.behaviour)), modes_),
                 1.0 / t.behaviour_hz, Phase::kDeliberate);
  if (parts.planner && !policy) {
    scheduler_.Add(std::move(parts.planner), 1.0 / t.planner_hz, Phase::kDeliberate);
  }
  scheduler_.Add(
      std::make_unique<TelemetryTask>(
          config_, TelemetrySources{&modes_, &gate_.counters(), &scheduler_, &telemetry_}),
      1.0 / t.telemetry_hz, Phase::kDeliberate);
  scheduler_.Add(std::make_unique<BeliefSnapshotTask>(), 1.0 / t.belief_hz, Phase::kDeliberate);
}

Firmware::Answer Firmware::Handle(const SensorFrame& frame) {
  Answer a;
  a.verdict = gate_.Admit(frame, &a.why);
  switch (a.verdict) {
    case FrameVerdict::kAccept:
      a.command = Step(frame);
      break;
    case FrameVerdict::kResend:
      a.command = last_command_;
      break;
    default:
      break;
  }
  return a;
}

void Firmware::Deliberate() {
  if (!deliberation_pending_) return;
  deliberation_pending_ = false;
  scheduler_.Tick(state_.frame.utime_us, state_, Phase::kDeliberate);
}

MotorCommand Firmware::Step(const SensorFrame& frame) {
  Deliberate();  // the previous frame's, if the driver did not run it
  state_.frame = frame;
  state_.now_s = frame.now_s();
  state_.pose = frame.pose;
  scheduler_.Tick(frame.utime_us, state_, Phase::kReact);
  motion_.Update(state_);
  deliberation_pending_ = true;
  MotorCommand cmd;
  cmd.nonce = frame.nonce;
  cmd.utime_us = frame.utime_us;
  cmd.tick = frame.tick;
  cmd.robot_id = config_.robot_id;
  cmd.wheels = state_.wheels;
  last_command_ = cmd;
  return cmd;
}

MotorCommand Firmware::StopCommand() const {
  MotorCommand cmd;
  cmd.robot_id = config_.robot_id;
  if (last_command_) {
    cmd.nonce = last_command_->nonce;
    cmd.utime_us = last_command_->utime_us;
    cmd.tick = last_command_->tick;
  }
  return cmd;
}

bool Firmware::TakeTelemetryDue() {
  const bool due = state_.telemetry_due;
  state_.telemetry_due = false;
  return due;
}

bool Firmware::TakeBeliefDue() {
  const bool due = state_.belief_due;
  state_.belief_due = false;
  return due;
}

}  // namespace pe::agent
