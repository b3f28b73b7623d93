#include "agent/scheduler.hpp"

#include <gtest/gtest.h>

#include "agent/state.hpp"

namespace pe::agent {
namespace {

class CountingTask : public Task {
 public:
  CountingTask(std::string name, std::vector<std::string>* log)
      : name_(std::move(name)), log_(log) {}
  std::string Name() const override { return name_; }
  void Run(AgentState&) override { log_->push_back(name_); }

 private:
  std::string name_;
  std::vector<std::string>* log_;
};

// A fake monotonic clock that jumps by `step_us` on every reading, so each run "takes" that long.
MonotonicClockUs FakeClock(std::int64_t step_us) {
  auto t = std::make_shared<std::int64_t>(0);
  return [t, step_us] { return *t += step_us; };
}

int Count(const std::vector<std::string>& log, const std::string& name) {
  return static_cast<int>(std::count(log.begin(), log.end(), name));
}

TEST(Scheduler, RunsTasksAtTheirRatesOnTheSensorClock) {
  std::vector<std::string> log;
  Scheduler s(FakeClock(1));
  s.Add(std::make_unique<CountingTask>("a20", &log), 1.0 / 20);
  s.Add(std::make_unique<CountingTask>("b10", &log), 1.0 / 10);
  s.Add(std::make_unique<CountingTask>("c5", &log), 1.0 / 5);
  AgentState state;
  for (int tick = 0; tick < 200; ++tick) s.Tick(tick * 50000, state);  // 10 s at 20 Hz
  EXPECT_EQ(Count(log, "a20"), 200);
  EXPECT_EQ(Count(log, "b10"), 100);
  EXPECT_EQ(Count(log, "c5"), 50);
  EXPECT_EQ(s.status()[1].runs, 100);
}

TEST(Scheduler, RatesDoNotDependOnHowLongTasksTake) {
  // Each run "takes" 0.2 s of wall time: rates still follow the sensor clock, and the slow runs
  // show as overruns.
  std::vector<std::string> log;
  Scheduler s(FakeClock(200000));
  s.Add(std::make_unique<CountingTask>("a20", &log), 1.0 / 20);
  s.Add(std::make_unique<CountingTask>("c5", &log), 1.0 / 5);
  AgentState state;
  for (int tick = 0; tick < 200; ++tick) s.Tick(tick * 50000, state);
  EXPECT_EQ(Count(log, "a20"), 200);
  EXPECT_EQ(Count(log, "c5"), 50);
  EXPECT_EQ(s.status()[0].overruns, 200);  // 0.2 s > 0.05 s
  EXPECT_EQ(s.status()[1].overruns, 0);    // 0.2 s == period, not longer
  EXPECT_DOUBLE_EQ(s.status()[0].max_run_us, 200000.0);
}

TEST(Scheduler, RunsInTheOrderAddedAndToleratesFrameJitter) {
  std::vector<std::string> log;
  Scheduler s(FakeClock(1));
  s.Add(std::make_unique<CountingTask>("first", &log), 1.0 / 20);
  s.Add(std::make_unique<CountingTask>("second", &log), 1.0 / 20);
  AgentState state;
  // Frames 2 ms early or late every other tick still run a 20 Hz task each frame.
  for (int tick = 0; tick < 100; ++tick) s.Tick(tick * 50000 + (tick % 2 ? -2000 : 2000), state);
  EXPECT_EQ(Count(log, "first"), 100);
  ASSERT_GE(log.size(), 2u);
  EXPECT_EQ(log[0], "first");
  EXPECT_EQ(log[1], "second");
}

TEST(Scheduler, SensorClockGapDoesNotCauseABurst) {
  std::vector<std::string> log;
  Scheduler s(FakeClock(1));
  s.Add(std::make_unique<CountingTask>("a10", &log), 1.0 / 10);
  AgentState state;
  s.Tick(0, state);
  s.Tick(5000000, state);  // 5 s later: one run, not fifty
  s.Tick(5050000, state);  // half a period later: not due
  s.Tick(5100000, state);
  EXPECT_EQ(Count(log, "a10"), 3);
}

}  // namespace
}  // namespace pe::agent
