#include "agent/firmware.hpp"

#include <gtest/gtest.h>

#include "agent/watchdog.hpp"
#include "test_world.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;

struct Rig {
  AgentConfig config = fake::TestConfig(Role::kEvader, "evader");
  fake::TestWorld world = fake::EmptyWorld(config);
  Pose2 pose{500 * kIn, 60 * kIn, DegToRad(150)};
  SensorFrame Frame(std::int64_t tick, std::int64_t nonce = 42) const {
    return fake::MakeFrame(config, world, pose, tick, nonce);
  }
};

TEST(Firmware, AnswersEachNewTickWithItsTickAndNonce) {
  Rig rig;
  Firmware fw(rig.config);
  for (int tick = 0; tick < 5; ++tick) {
    const Firmware::Answer a = fw.Handle(rig.Frame(tick));
    EXPECT_EQ(a.verdict, FrameVerdict::kAccept);
    ASSERT_TRUE(a.command);
    EXPECT_EQ(a.command->tick, tick);
    EXPECT_EQ(a.command->nonce, 42);
    EXPECT_EQ(a.command->robot_id, "evader");
  }
  EXPECT_EQ(fw.counters().accepted, 5);
  EXPECT_EQ(fw.state().behaviour.mode, "go_to_goal");
}

TEST(Firmware, ResendGetsTheCachedCommandWithoutRunningTasks) {
  Rig rig;
  rig.config.control.random_walk_s = 100.0;
  Firmware fw(rig.config);
  const MotorCommand first = *fw.Handle(rig.Frame(0)).command;
  const std::int64_t runs = fw.task_status()[0].runs;
  rig.pose.theta += 1.0;  // a resend with other content must still get the cached answer
  const Firmware::Answer again = fw.Handle(rig.Frame(0));
  EXPECT_EQ(again.verdict, FrameVerdict::kResend);
  ASSERT_TRUE(again.command);
  EXPECT_EQ(*again.command, first);
  EXPECT_EQ(fw.task_status()[0].runs, runs);  // nothing ran
  EXPECT_EQ(fw.counters().repeated, 1);
}

TEST(Firmware, StaleForeignAndMalformedFramesAreIgnoredAndCounted) {
  Rig rig;
  Firmware fw(rig.config);
  fw.Handle(rig.Frame(0));
  fw.Handle(rig.Frame(3));  // a gap is fine
  EXPECT_EQ(fw.Handle(rig.Frame(2)).verdict, FrameVerdict::kStale);
  EXPECT_EQ(fw.Handle(rig.Frame(4, 99)).verdict, FrameVerdict::kForeign);
  SensorFrame nan_pose = rig.Frame(5);
  nan_pose.pose.x = std::nan("");
  SensorFrame wrong_id = rig.Frame(5);
  wrong_id.robot_id = "pursuer";
  SensorFrame few_rays = rig.Frame(5);
  few_rays.rays.pop_back();
  SensorFrame bad_index = rig.Frame(5);
  bad_index.rays[0].hit = RayHit::kRobot;
  bad_index.rays[0].robot_index = 3;
  for (const SensorFrame& f : {nan_pose, wrong_id, few_rays, bad_index}) {
    const Firmware::Answer a = fw.Handle(f);
    EXPECT_EQ(a.verdict, FrameVerdict::kMalformed);
    EXPECT_FALSE(a.command);
    EXPECT_FALSE(a.why.empty());
  }
  fw.CountUndecodable();
  const FrameCounters& c = fw.counters();
  EXPECT_EQ(c.accepted, 2);
  EXPECT_EQ(c.stale, 1);
  EXPECT_EQ(c.foreign, 1);
  EXPECT_EQ(c.rejected, 5);
  EXPECT_EQ(fw.Handle(rig.Frame(5)).verdict, FrameVerdict::kAccept);  // still serving
}

// The configured field of view and tick rate are what frames are checked against: rays outside
// the field of view, or a utime that is not the tick at tick_hz (a simulator at another rate),
// are malformed frames, refused and counted.
TEST(Firmware, FramesOutsideTheConfiguredFieldOfViewOrRateAreRejected) {
  Rig rig;
  rig.config.vision.fov_deg = 180.0;
  Firmware fw(rig.config);
  EXPECT_EQ(fw.Handle(rig.Frame(0)).verdict, FrameVerdict::kAccept);  // rays within +-90 degrees
  SensorFrame behind = rig.Frame(1);
  behind.rays[0].angle_rad = 2.0f;  // 115 degrees off the heading
  SensorFrame other_rate = rig.Frame(1);
  other_rate.utime_us = 2 * other_rate.utime_us + 1000;  // tick 1 at 10 Hz, not at 20
  for (const SensorFrame& f : {behind, other_rate}) {
    const Firmware::Answer a = fw.Handle(f);
    EXPECT_EQ(a.verdict, FrameVerdict::kMalformed) << a.why;
    EXPECT_FALSE(a.command);
  }
  EXPECT_NE(fw.Handle(behind).why.find("field of view"), std::string::npos);
  EXPECT_NE(fw.Handle(other_rate).why.find("tick_hz"), std::string::npos);
  EXPECT_EQ(fw.counters().rejected, 4);
  EXPECT_EQ(fw.Handle(rig.Frame(1)).verdict, FrameVerdict::kAccept);
}

TEST(Firmware, FramesBeyondWhatTheRobotCanSenseAreRejected) {
  Rig rig;
  Firmware fw(rig.config);
  fw.Handle(rig.Frame(0));
  SensorFrame far_pose = rig.Frame(1);
  far_pose.pose.x = 1e300;  // finite, but a kilometre-scale ray walk for the mapping task
  SensorFrame long_ray = rig.Frame(1);
  long_ray.rays[0].distance_m = 1e9;
  SensorFrame long_range = rig.Frame(1);
  long_range.ranges[0].distance_m = 50.0;
  for (const SensorFrame& f : {far_pose, long_ray, long_range}) {
    const Firmware::Answer a = fw.Handle(f);
    EXPECT_EQ(a.verdict, FrameVerdict::kMalformed) << a.why;
    EXPECT_FALSE(a.command);
  }
  EXPECT_EQ(fw.counters().rejected, 3);
  EXPECT_EQ(fw.Handle(rig.Frame(1)).verdict, FrameVerdict::kAccept);
}

TEST(Firmware, TheFirstValidFrameLatchesTheNonce) {
  Rig rig;
  Firmware fw(rig.config);
  SensorFrame bad = rig.Frame(0, 7);
  bad.robot_id = "x";
  fw.Handle(bad);                                                        // malformed: no latch
  EXPECT_EQ(fw.Handle(rig.Frame(1, 8)).verdict, FrameVerdict::kAccept);  // latches 8
  EXPECT_EQ(fw.Handle(rig.Frame(2, 7)).verdict, FrameVerdict::kForeign);
}

TEST(Firmware, SameFramesAndSeedGiveTheSameCommands) {
  Rig rig;
  rig.config.role = Role::kPursuer;
  rig.config.robot_id = "pursuer";
  rig.config.goal.reset();
  rig.world.other_id = "evader";
  Firmware a(rig.config);
  Firmware b(rig.config);
  AgentConfig other_seed = rig.config;
  other_seed.seed = 2;
  Firmware c(other_seed);
  bool differs = false;
  for (int tick = 0; tick < 200; ++tick) {
    rig.pose.theta = 0.01 * tick;  // the pursuer walks at random (no sighting)
    const SensorFrame f = rig.Frame(tick);
    const MotorCommand ca = a.Step(f);
    EXPECT_EQ(ca, b.Step(f));
    differs = differs || !(ca == c.Step(f));
  }
  EXPECT_TRUE(differs);  // the seed matters
  EXPECT_EQ(a.state().behaviour.mode, "random_walk");
}

// The command of a frame is computed before map, behaviour and planner run on it, and the
// episode does not depend on when the driver runs that deliberation (at once, or lazily when the
// next frame arrives): lockstep stays bit-exact.
TEST(Firmware, TheCommandGoesOutBeforeDeliberationAndItsTimingDoesNotMatter) {
  Rig rig;
  Firmware eager(rig.config);
  Firmware lazy(rig.config);
  const auto runs_of = [](const Firmware& fw, const std::string& task) {
    for (const TaskStatus& s : fw.task_status()) {
      if (s.name == task) return s.runs;
    }
    ADD_FAILURE() << "no task " << task;
    return std::int64_t{-1};
  };
  ASSERT_TRUE(eager.Handle(rig.Frame(0)).command);
  EXPECT_EQ(runs_of(eager, "motor_control"), 1);
  EXPECT_EQ(runs_of(eager, "mapping"), 0);
  EXPECT_EQ(runs_of(eager, "behaviour"), 0);
  eager.Deliberate();
  EXPECT_EQ(runs_of(eager, "mapping"), 1);
  EXPECT_EQ(runs_of(eager, "behaviour"), 1);
  eager.Deliberate();  // once per frame only
  EXPECT_EQ(runs_of(eager, "behaviour"), 1);

  lazy.Handle(rig.Frame(0));
  for (int tick = 1; tick < 120; ++tick) {
    rig.pose.y += 0.5 * kIn;
    rig.pose.theta += 0.01;
    const Firmware::Answer a = eager.Handle(rig.Frame(tick));
    eager.Deliberate();
    const Firmware::Answer b = lazy.Handle(rig.Frame(tick));
    ASSERT_TRUE(a.command && b.command);
    ASSERT_EQ(*a.command, *b.command) << "tick " << tick;
  }
  EXPECT_EQ(runs_of(lazy, "behaviour"), 119);  // the last frame's deliberation is still pending
  EXPECT_EQ(runs_of(eager, "behaviour"), 120);
}

TEST(Firmware, TelemetryAndBeliefComeAtTheirRates) {
  Rig rig;
  Firmware fw(rig.config);
  int telemetry = 0;
  int belief = 0;
  for (int tick = 0; tick < 100; ++tick) {  // 5 s of sensor time
    rig.pose.y += kIn;                      // making progress: not stuck
    fw.Handle(rig.Frame(tick));
    fw.Deliberate();  // as the LCM driver does once the command is out
    telemetry += fw.TakeTelemetryDue();
    belief += fw.TakeBeliefDue();
  }
  EXPECT_EQ(telemetry, 25);
  EXPECT_EQ(belief, 5);
  const TelemetryData& t = fw.telemetry();
  EXPECT_EQ(t.mode, "go_to_goal");
  ASSERT_TRUE(t.goal);
  EXPECT_EQ(t.counters.accepted, 97);  // the last record was filled at tick 96
  EXPECT_EQ(t.tasks.size(), fw.task_status().size());
  ASSERT_FALSE(t.mode_time_s.empty());
  EXPECT_EQ(t.mode_time_s[0].first, "go_to_goal");
  EXPECT_NEAR(t.mode_time_s[0].second, 96 * 0.05, 1e-9);
}

TEST(Firmware, AStuckEvaderWalksAtRandomForAWhile) {
  Rig rig;  // the pose never changes: no progress while trying to move
  Firmware fw(rig.config);
  int tick = 0;
  const auto handle = [&](int k) {
    fw.Handle(rig.Frame(k));
    fw.Deliberate();
  };
  for (; tick < 59; ++tick) handle(tick);
  EXPECT_EQ(fw.state().behaviour.mode, "go_to_goal");
  for (; tick < 62; ++tick) handle(tick);
  EXPECT_EQ(fw.state().behaviour.mode, "random_walk");  // stuck after the 3 s window
  for (; tick < 122; ++tick) {
    rig.pose.y += kIn;
    handle(tick);
  }
  EXPECT_EQ(fw.state().behaviour.mode, "go_to_goal");  // back after random_walk_s = 3 s
}

TEST(Policies, ParkedLineAndCircle) {
  Rig rig;
  Firmware parked(rig.config, Policy::kParked);
  Firmware line(rig.config, Policy::kLine);
  Firmware circle(rig.config, Policy::kCircle);
  // A policy is a behaviour: it decides on a frame after that frame's command is out, so its
  // wheels show from the second frame on.
  for (Firmware* fw : {&parked, &line, &circle}) {
    EXPECT_EQ(fw->Step(rig.Frame(0)).wheels, WheelSpeeds{});
  }
  const SensorFrame f = rig.Frame(1);
  EXPECT_EQ(parked.Step(f).wheels, WheelSpeeds{});
  EXPECT_EQ(line.Step(f).wheels, (WheelSpeeds{1.0, 1.0}));
  const WheelSpeeds w = circle.Step(f).wheels;
  EXPECT_DOUBLE_EQ(w.right, 1.0);
  // Turn radius of the centre: b/2 * (r + l) / (r - l) = the configured 1 m.
  const double b = rig.config.footprint.base_m;
  EXPECT_NEAR(b / 2 * (w.right + w.left) / (w.right - w.left), 1.0, 1e-12);
  EXPECT_EQ(line.state().behaviour.mode, "line");
}

TEST(Policies, LineStillAvoidsWalls) {
  Rig rig;
  rig.pose = {100 * kIn, 300 * kIn, 0.0};
  fake::FillBox(rig.world.grid, {120 * kIn, 0}, {130 * kIn, 599 * kIn});
  Firmware line(rig.config, Policy::kLine);
  line.Step(rig.Frame(0));  // the policy decides "ahead" on this frame
  const WheelSpeeds w = line.Step(rig.Frame(1)).wheels;
  EXPECT_LE(w.left + w.right, 1e-12);  // stopped, turning away
  EXPECT_NE(w.left, w.right);
}

TEST(Watchdog, StopsResumesAndExits) {
  WatchdogConfig c;  // 0.5 s, 10 s, 60 s
  Watchdog w(c, 0.0);
  EXPECT_EQ(w.Poll(1.0), WatchdogAction::kNone);  // waiting for the first frame
  EXPECT_EQ(w.Poll(60.0), WatchdogAction::kExit);
  Watchdog d(c, 0.0);
  d.OnFrame(1.0);
  EXPECT_EQ(d.Poll(1.4), WatchdogAction::kNone);
  EXPECT_EQ(d.Poll(1.5), WatchdogAction::kStopMotors);
  EXPECT_EQ(d.Poll(1.6), WatchdogAction::kNone);
  EXPECT_EQ(d.Poll(2.0), WatchdogAction::kStopMotors);  // repeated while silent
  EXPECT_TRUE(d.OnFrame(2.1));                          // resumed
  EXPECT_FALSE(d.silent());
  EXPECT_EQ(d.Poll(12.0), WatchdogAction::kStopMotors);
  EXPECT_EQ(d.Poll(12.1), WatchdogAction::kExit);
  EXPECT_NE(d.ExitReason().find("exit_after_silence_s"), std::string::npos);
}

}  // namespace
}  // namespace pe::agent
