#include "agent/scheduler.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

namespace pe::agent {

std::int64_t SteadyClockUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Scheduler::Scheduler(MonotonicClockUs clock) : clock_(std::move(clock)) {}

void Scheduler::Add(std::unique_ptr<Task> task, double period_s, Phase phase) {
  assert(task && period_s > 0.0);
  TaskStatus s;
  s.name = task->Name();
  s.period_s = period_s;
  s.phase = phase;
  status_.push_back(s);
  Entry e;
  e.task = std::move(task);
  e.period_us = std::max<std::int64_t>(1, std::llround(period_s * 1e6));
  tasks_.push_back(std::move(e));
}

void Scheduler::Tick(std::int64_t utime_us, AgentState& state, Phase phase) {
  if (utime_us > last_utime_us_) frame_interval_us_ = utime_us - last_utime_us_;
  last_utime_us_ = utime_us;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (status_[i].phase != phase) continue;
    Entry& e = tasks_[i];
    if (!e.started) {
      e.started = true;
      e.next_due_us = utime_us;
    }
    std::int64_t tolerance_us = e.period_us / 4;
    if (frame_interval_us_ > 0) tolerance_us = std::min(tolerance_us, (frame_interval_us_ - 1) / 2);
    if (utime_us < e.next_due_us - tolerance_us) continue;
    TaskStatus& s = status_[i];
    e.next_due_us += e.period_us;
    // After a gap longer than a period, keep the phase of this run rather than catching up; the
    // due times passed over are counted.
    if (e.next_due_us <= utime_us) {
      s.skipped += (utime_us - e.next_due_us) / e.period_us + 1;
      e.next_due_us = utime_us + e.period_us;
    }
    if (s.runs > 0) {
      s.max_gap_s =
          std::max(s.max_gap_s, static_cast<double>(utime_us - e.last_run_utime_us) * 1e-6);
    }
    e.last_run_utime_us = utime_us;

    const std::int64_t t0 = clock_();
    e.task->Run(state);
    const double run_us = static_cast<double>(clock_() - t0);
    ++s.runs;
    s.last_run_us = run_us;
    s.max_run_us = std::max(s.max_run_us, run_us);
    s.total_run_us += run_us;
    if (run_us > static_cast<double>(e.period_us)) ++s.overruns;
  }
}

}  // namespace pe::agent
