// Every pe message type survives an encode/decode round trip, and a truncated payload is refused.

#include <gtest/gtest.h>

#include <pe/agent_telemetry_t.hpp>
#include <pe/belief_map_t.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/provenance_t.hpp>
#include <pe/robot_state_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>

#include <vector>

namespace {

template <typename T>
T RoundTrip(const T& in) {
  std::vector<char> buf(static_cast<std::size_t>(in.getEncodedSize()));
  EXPECT_EQ(in.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  T out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  // A truncated payload must fail to decode.
  T cut;
  EXPECT_LT(cut.decode(buf.data(), 0, static_cast<int>(buf.size()) - 1), 0);
  return out;
}

TEST(Messages, MotorCommand) {
  pe::motor_command_t m;
  m.nonce = 42;
  m.utime = 50000;
  m.tick = 1;
  m.robot_id = "E1";
  m.left = -0.25;
  m.right = 1.0;
  m.has_seed = true;
  m.seed = static_cast<std::int64_t>(0xfedcba9876543210ULL);  // an unsigned seed, bit for bit
  const auto r = RoundTrip(m);
  EXPECT_TRUE(r.has_seed);
  EXPECT_EQ(static_cast<std::uint64_t>(r.seed), 0xfedcba9876543210ULL);
  EXPECT_EQ(r.nonce, 42);
  EXPECT_EQ(r.tick, 1);
  EXPECT_EQ(r.robot_id, "E1");
  EXPECT_EQ(r.left, -0.25);
  EXPECT_EQ(r.right, 1.0);
}

TEST(Messages, SensorFrame) {
  pe::sensor_frame_t f{};
  f.nonce = 7;
  f.tick = 3;
  f.robot_id = "P1";
  f.x = 1.5;
  f.theta = -0.5;
  for (int i = 0; i < 3; ++i) {
    f.range_angle[i] = i;
    f.range_distance[i] = 0.1 * i;
    f.range_max[i] = 0.3;
  }
  f.num_rays = 2;
  f.ray_angle = {0.0f, 1.0f};
  f.ray_distance = {2.0f, 6.096f};
  f.ray_hit = {pe::sensor_frame_t::HIT_ROBOT, pe::sensor_frame_t::HIT_NOTHING};
  f.ray_class = {pe::sensor_frame_t::CLASS_EVADER, pe::sensor_frame_t::CLASS_NONE};
  f.ray_robot = {0, -1};
  f.num_robot_ids = 1;
  f.robot_ids = {"E1"};
  f.vision_range = 6.096;
  const auto r = RoundTrip(f);
  EXPECT_EQ(r.robot_id, "P1");
  EXPECT_EQ(r.range_distance[2], 0.2);
  EXPECT_EQ(r.ray_distance, f.ray_distance);
  EXPECT_EQ(r.ray_hit, f.ray_hit);
  EXPECT_EQ(r.ray_class, f.ray_class);
  EXPECT_EQ(r.ray_robot, f.ray_robot);
  EXPECT_EQ(r.robot_ids, f.robot_ids);
}

TEST(Messages, WorldStateWithRobots) {
  pe::world_state_t w{};
  w.nonce = 1;
  w.tick = 9;
  w.num_robots = 2;
  w.robots.resize(2);
  w.robots[0].robot_id = "P1";
  w.robots[0].role = "pursuer";
  w.robots[0].x = 1.25;
  w.robots[1].robot_id = "E1";
  w.robots[1].blocked = true;
  w.robots[1].distance_travelled_m = 3.5;
  const auto r = RoundTrip(w);
  ASSERT_EQ(r.robots.size(), 2u);
  EXPECT_EQ(r.robots[0].role, "pursuer");
  EXPECT_EQ(r.robots[0].x, 1.25);
  EXPECT_TRUE(r.robots[1].blocked);
  EXPECT_EQ(r.robots[1].distance_travelled_m, 3.5);
  pe::robot_state_t one = w.robots[1];
  EXPECT_EQ(RoundTrip(one).robot_id, "E1");
}

TEST(Messages, EpisodeStatusAndProvenance) {
  pe::episode_status_t e{};
  e.state = pe::episode_status_t::ABORTED;
  e.outcome = "aborted";
  e.reason = "robot E1 silent";
  e.frames_resent = 12;
  const auto re = RoundTrip(e);
  EXPECT_EQ(re.state, int{pe::episode_status_t::ABORTED});
  EXPECT_EQ(re.reason, "robot E1 silent");
  EXPECT_EQ(re.frames_resent, 12);
  pe::provenance_t p{};
  p.scenario_yaml = "map: ../arena.yaml\n";
  p.map_sha256 = std::string(64, 'a');
  p.seed = 99;
  p.clock_mode = "lockstep";
  const auto rp = RoundTrip(p);
  EXPECT_EQ(rp.scenario_yaml, p.scenario_yaml);
  EXPECT_EQ(rp.map_sha256, p.map_sha256);
  EXPECT_EQ(rp.seed, 99);
}

TEST(Messages, TelemetryAndBeliefMap) {
  pe::agent_telemetry_t t{};
  t.robot_id = "P1";
  t.num_modes = 2;
  t.mode_names = {"explore", "pursue"};
  t.mode_time_s = {1.5, 2.5};
  t.path_len = 2;
  t.path_x = {1.0f, 2.0f};
  t.path_y = {3.0f, 4.0f};
  t.num_tasks = 1;
  t.task_names = {"sensing"};
  t.task_period_s = {0.05};
  t.task_last_run_us = {10.0};
  t.task_max_run_us = {20.0};
  t.task_runs = {5};
  t.task_overruns = {0};
  const auto rt = RoundTrip(t);
  EXPECT_EQ(rt.mode_names, t.mode_names);
  EXPECT_EQ(rt.mode_time_s, t.mode_time_s);
  EXPECT_EQ(rt.path_y, t.path_y);
  EXPECT_EQ(rt.task_runs, t.task_runs);
  pe::belief_map_t b{};
  b.width = 2;
  b.height = 1;
  b.num_bytes = 3;
  b.cells_zlib = {0x78, 0x9c, 0x01};  // the bytes as they are: common/belief_code.hpp reads them
  const auto rb = RoundTrip(b);
  EXPECT_EQ(rb.cells_zlib, b.cells_zlib);
}

}  // namespace
