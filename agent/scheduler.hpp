#pragma once
// A fixed-rate scheduler on the sensor clock (frame utime, never the wall clock): each task has a
// period; on every Tick() the tasks whose due time has come run, in the order they were added.
// Run times are measured with a monotonic clock for status figures only.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/task.hpp"

namespace pe::agent {

// Monotonic microseconds, for status figures only (run times). Tests may pass a fake.
using MonotonicClockUs = std::function<std::int64_t()>;
std::int64_t SteadyClockUs();

// When in the handling of a frame a task runs. React tasks run before the motor command goes out;
// deliberate tasks (mapping, behaviour, planner, telemetry) run after it, while the simulator or
// the robot executes the command, so that their cost is not in the command's latency. Their
// results reach the motors with the next frame, as with a real robot's anytime planner.
enum class Phase { kReact, kDeliberate };

struct TaskStatus {
  std::string name;
  double period_s = 0.0;
  Phase phase = Phase::kReact;
  std::int64_t runs = 0;
  double last_run_us = 0.0;
  double max_run_us = 0.0;
  double total_run_us = 0.0;  // over all runs: mean = total / runs
  std::int64_t overruns = 0;  // runs that took longer than the period
  // Due times passed over because the sensor clock jumped past them (frames the agent did not
  // handle: a slow agent in real time answers the newest frame only). Of a deliberate task: its
  // skipped deliberations.
  std::int64_t skipped = 0;
  // The longest sensor time between two runs [s] (0 before the second run).
  double max_gap_s = 0.0;
};

class Scheduler {
 public:
  explicit Scheduler(MonotonicClockUs clock = SteadyClockUs);

  // period_s > 0. A task first runs on the first Tick() of its phase.
  void Add(std::unique_ptr<Task> task, double period_s, Phase phase = Phase::kReact);

  // Runs every due task at sensor time utime_us. A task is due when the sensor time has reached
  // its next due time, less a tolerance for frame jitter (a quarter of the task's period, but
  // under half the last frame interval so that a slower task never runs a frame early); due times
  // advance by whole periods (no drift), and skip ahead when the clock jumped past more than one
  // period.
  // Runs the due tasks of one phase; a frame is handled by Tick(kReact) then Tick(kDeliberate)
  // with the same utime_us.
  void Tick(std::int64_t utime_us, AgentState& state, Phase phase);
  // Both phases, in order.
  void Tick(std::int64_t utime_us, AgentState& state) {
    Tick(utime_us, state, Phase::kReact);
    Tick(utime_us, state, Phase::kDeliberate);
  }

  const std::vector<TaskStatus>& status() const { return status_; }
  std::size_t size() const { return tasks_.size(); }

 private:
  struct Entry {
    std::unique_ptr<Task> task;
    std::int64_t period_us = 0;
    std::int64_t next_due_us = 0;
    std::int64_t last_run_utime_us = 0;
    bool started = false;
  };
  MonotonicClockUs clock_;
  std::vector<Entry> tasks_;
  std::vector<TaskStatus> status_;
  std::int64_t last_utime_us_ = 0;
  std::int64_t frame_interval_us_ = 0;  // 0 until two frames were seen
};

}  // namespace pe::agent
