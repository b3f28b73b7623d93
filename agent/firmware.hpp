#pragma once
// The agent firmware without any bus: builds the tasks from the configuration and runs them on
// each sensor frame. Completely deterministic given the frames and the seed (wall time only
// feeds the task-status figures).
//
// Task order and rates (timing block of the config): sensing, mapping, behaviour, [planner],
// motor_control, telemetry (5 Hz), belief_snapshot (1 Hz).
//
// Plug-in seams:
//  - FirmwareParts::behaviour: a Behaviour (agent/behaviour.hpp) replacing SimpleBehaviour;
//  - FirmwareParts::planner: a Task that reads state.behaviour (goal, flee), state.pose and
//    state.belief and writes state.path (PlannedPath); motor control follows state.path.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "agent/behaviour.hpp"
#include "agent/config.hpp"
#include "agent/frame_gate.hpp"
#include "agent/hal/motor_command.hpp"
#include "agent/hal/sensor_frame.hpp"
#include "agent/mode_timer.hpp"
#include "agent/motion_account.hpp"
#include "agent/policies/policy.hpp"
#include "agent/scheduler.hpp"
#include "agent/state.hpp"
#include "agent/telemetry.hpp"

namespace pe::agent {

struct FirmwareParts {
  std::unique_ptr<Behaviour> behaviour;  // null: SimpleBehaviour; ignored under a policy
  std::unique_ptr<Task> planner;         // null: no planner (motor control steers to the goal)
};

class Firmware {
 public:
  explicit Firmware(const AgentConfig& config, std::optional<Policy> policy = std::nullopt,
                    FirmwareParts parts = {}, MonotonicClockUs clock = SteadyClockUs);
  Firmware(const Firmware&) = delete;
  Firmware& operator=(const Firmware&) = delete;

  struct Answer {
    FrameVerdict verdict = FrameVerdict::kMalformed;
    std::optional<MotorCommand> command;  // what to publish, if anything
    std::string why;                      // reason of a rejection
  };
  // The lockstep rule: a new tick runs the react tasks and returns their command; the tick last
  // answered gets the cached command again without running anything; stale, foreign and
  // malformed frames get nothing. The deliberate tasks of an accepted frame run in Deliberate(),
  // which the driver calls once the command is out; if it was not called, the next accepted frame
  // runs it first, so each accepted frame is deliberated exactly once and in order either way
  // (the episode does not depend on when the driver calls it).
  Answer Handle(const SensorFrame& frame);
  // Runs the deliberate tasks on the last accepted frame, if they have not run yet.
  void Deliberate();

  // Handle's work on `frame` without the acceptance checks (the pending deliberation first, then
  // the react tasks), returning the command.
  MotorCommand Step(const SensorFrame& frame);

  // Zero wheels, stamped with the last answered frame (the watchdog's stop command).
  MotorCommand StopCommand() const;
  void CountUndecodable() { gate_.CountUndecodable(); }
  void CountSuperseded() { gate_.CountSuperseded(); }
  // What Handle would make of the frame now, without counting or running anything.
  FrameVerdict Classify(const SensorFrame& frame) const { return gate_.Classify(frame); }

  // True once per due telemetry record / belief snapshot.
  bool TakeTelemetryDue();
  bool TakeBeliefDue();

  const AgentConfig& config() const { return config_; }
  const AgentState& state() const { return state_; }
  const TelemetryData& telemetry() const { return telemetry_; }
  // Sensor time spent in each behaviour mode so far (Fig. 6).
  const std::vector<std::pair<std::string, double>>& mode_times() const { return modes_.times(); }
  const FrameCounters& counters() const { return gate_.counters(); }
  const std::vector<TaskStatus>& task_status() const { return scheduler_.status(); }
  const std::optional<MotorCommand>& last_command() const { return last_command_; }
  // Stuck-detector firings, stalled time and declared holds (the summary's stall figures).
  const MotionAccount& motion() const { return motion_; }

 private:
  AgentConfig config_;
  FrameGate gate_;
  ModeTimer modes_;
  TelemetryData telemetry_;
  AgentState state_;
  Scheduler scheduler_;
  MotionAccount motion_;
  std::optional<MotorCommand> last_command_;
  bool deliberation_pending_ = false;
};

}  // namespace pe::agent
