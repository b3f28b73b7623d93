#include "agent/drivers/lcm_driver.hpp"

#include <lcm/lcm-cpp.hpp>
#include <pe/agent_telemetry_t.hpp>
#include <pe/belief_map_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/sensor_frame_t.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "agent/scheduler.hpp"
#include "common/belief_code.hpp"
#include "common/input_error.hpp"
#include "common/lcm_decode.hpp"

namespace pe::agent {
namespace {

// LCM's default queue of 30 drops the newest messages when full; frames come in bursts after a
// stall, and a dropped frame costs a resend round trip.
constexpr int kSensorQueueCapacity = 1000;
// How long one handleTimeout() waits, so that the watchdog and the stop flag are polled.
constexpr int kPollMs = 10;
// Rejected frames are reported on stderr up to this many times (they are always counted).
constexpr std::int64_t kMaxRejectionReports = 10;

double MonotonicS() { return static_cast<double>(SteadyClockUs()) * 1e-6; }

// Converts a decoded message; returns false (with a reason) when its arrays disagree with its
// counts (a hand-made or corrupted message).
bool ToFrame(const pe::sensor_frame_t& m, SensorFrame& f, std::string& why) {
  const std::size_t n = static_cast<std::size_t>(std::max<int16_t>(0, m.num_rays));
  if (m.num_rays < 0 || m.ray_angle.size() != n || m.ray_distance.size() != n ||
      m.ray_hit.size() != n || m.ray_class.size() != n || m.ray_robot.size() != n ||
      m.num_robot_ids < 0 || m.robot_ids.size() != static_cast<std::size_t>(m.num_robot_ids)) {
    why = "array sizes disagree with num_rays / num_robot_ids";
    return false;
  }
  f.nonce = m.nonce;
  f.utime_us = m.utime;
  f.tick = m.tick;
  f.robot_id = m.robot_id;
  f.pose = {m.x, m.y, m.theta};
  for (int i = 0; i < 3; ++i) f.ranges[i] = {m.range_angle[i], m.range_distance[i], m.range_max[i]};
  f.rays.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    VisionRay& r = f.rays[i];
    r.angle_rad = m.ray_angle[i];
    r.distance_m = m.ray_distance[i];
    r.hit = static_cast<RayHit>(m.ray_hit[i]);
    r.robot_class = static_cast<RobotClass>(m.ray_class[i]);
    r.robot_index = m.ray_robot[i];
  }
  f.robot_ids = m.robot_ids;
  f.vision_range_m = m.vision_range;
  return true;
}

}  // namespace

LcmDriver::LcmDriver(Firmware& firmware, DriverOptions options)
    : fw_(firmware),
      options_(std::move(options)),
      lcm_(std::make_unique<lcm::LCM>(options_.lcm_url)),
      watchdog_(firmware.config().watchdog, MonotonicS()) {
  if (!lcm_->good()) {
    throw InputError("--lcm-url: cannot open LCM with '" + options_.lcm_url + "'");
  }
  const std::string& id = fw_.config().robot_id;
  motor_channel_ = "MOTOR_" + id;
  telemetry_channel_ = "TELEMETRY_" + id;
  belief_channel_ = "BELIEF_" + id;
  lcm::Subscription* sub = lcm_->subscribe("SENSORS_" + id, &LcmDriver::OnSensors, this);
  sub->setQueueCapacity(kSensorQueueCapacity);
}

LcmDriver::~LcmDriver() = default;

void LcmDriver::Info(const std::string& line) const {
  if (!options_.quiet) std::cerr << "pe_agent " << fw_.config().robot_id << ": " << line << "\n";
}

void LcmDriver::OnSensors(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  pe::sensor_frame_t msg;
  SensorFrame frame;
  std::string why;
  if (DecodeUntrusted(msg, rbuf->data, static_cast<int>(rbuf->data_size)) < 0) {
    fw_.CountUndecodable();
    ReportIgnored("rejected",
                  "payload does not decode as sensor_frame_t (truncated, or built from other "
                  ".lcm files)");
    return;
  }
  if (!ToFrame(msg, frame, why)) {
    fw_.CountUndecodable();
    ReportIgnored("rejected", why);
    return;
  }
  // Only a new tick of this episode waits to be superseded. Anything else (a resend, a stale,
  // foreign or malformed frame) is served at once, so that it is answered or counted as before
  // and can never push a good frame out of the queue.
  if (fw_.Classify(frame) != FrameVerdict::kAccept) {
    Serve(frame);
    return;
  }
  if (pending_ && pending_->nonce != frame.nonce) {
    // Before the episode's nonce is latched: the first frame decides, as it always did.
    ServePending();
    if (fw_.Classify(frame) != FrameVerdict::kAccept) {
      Serve(frame);
      return;
    }
  }
  if (pending_ && frame.tick == pending_->tick) {
    ++pending_copies_;  // a resend of the waiting frame (the same tick of the same episode)
    return;
  }
  if (pending_) {
    if (frame.tick < pending_->tick) {  // out of order: the newer one stays
      fw_.CountSuperseded();
      return;
    }
    for (int i = 0; i <= pending_copies_; ++i) fw_.CountSuperseded();  // it and its copies
    pending_copies_ = 0;
  }
  pending_ = std::move(frame);
}

void LcmDriver::ReportIgnored(const std::string& verdict, const std::string& why) {
  if (rejections_reported_ >= kMaxRejectionReports) return;
  ++rejections_reported_;
  std::cerr << "pe_agent " << fw_.config().robot_id << ": ignored a frame (" << verdict
            << "): " << why << "\n";
}

void LcmDriver::ServePending() {
  const SensorFrame frame = std::move(*pending_);
  pending_.reset();
  Serve(frame);
  // Copies of it that came while it waited are resends: answered from the cache, as ever.
  for (; pending_copies_ > 0; --pending_copies_) Serve(frame);
}

void LcmDriver::Serve(const SensorFrame& frame) {
  const Firmware::Answer answer = fw_.Handle(frame);
  if (answer.command) {
    if (watchdog_.OnFrame(MonotonicS())) Info("sensor frames resumed");
    stop_reported_ = false;
    Publish(*answer.command);
  } else {
    ReportIgnored(VerdictName(answer.verdict), answer.why);
  }
  if (answer.verdict == FrameVerdict::kAccept) {
    // The command is out: map, behaviour and planner now run while the simulator (or the robot)
    // executes it, instead of delaying it.
    fw_.Deliberate();
    if (options_.test_deliberate_delay_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(options_.test_deliberate_delay_ms));
    }
    // Taken whether or not they are sent, so that the firmware runs the same without --monitor.
    if (fw_.TakeTelemetryDue() && options_.monitor) PublishTelemetry();
    if (fw_.TakeBeliefDue() && options_.monitor) PublishBelief();
  }
}

void LcmDriver::Publish(const MotorCommand& cmd) {
  pe::motor_command_t m;
  m.nonce = cmd.nonce;
  m.utime = cmd.utime_us;
  m.tick = cmd.tick;
  m.robot_id = cmd.robot_id;
  m.left = cmd.wheels.left;
  m.right = cmd.wheels.right;
  m.has_seed = options_.reported_seed.has_value();
  m.seed = static_cast<std::int64_t>(options_.reported_seed.value_or(0));
  lcm_->publish(motor_channel_, &m);
}

void LcmDriver::PublishTelemetry() {
  const TelemetryData& t = fw_.telemetry();
  pe::agent_telemetry_t m;
  m.nonce = t.nonce;
  m.utime = t.utime_us;
  m.tick = t.tick;
  m.robot_id = t.robot_id;
  m.role = t.role;
  m.mode = t.mode;
  m.num_modes = static_cast<int16_t>(t.mode_time_s.size());
  for (const auto& [name, s] : t.mode_time_s) {
    m.mode_names.push_back(name);
    m.mode_time_s.push_back(s);
  }
  m.has_goal = t.goal.has_value();
  m.goal_x = t.goal ? t.goal->x() : 0.0;
  m.goal_y = t.goal ? t.goal->y() : 0.0;
  m.path_len = static_cast<int16_t>(std::min<std::size_t>(t.path.size(), 4096));
  for (int16_t i = 0; i < m.path_len; ++i) {
    m.path_x.push_back(static_cast<float>(t.path[i].x()));
    m.path_y.push_back(static_cast<float>(t.path[i].y()));
  }
  m.path_feasible = t.path_feasible;
  m.path_cost = t.path_cost;
  m.planner_cycles = t.planner_cycles;
  m.has_prediction = t.prediction.has_value();
  m.prediction_x = t.prediction ? t.prediction->x() : 0.0;
  m.prediction_y = t.prediction ? t.prediction->y() : 0.0;
  m.prediction_pattern = t.prediction_pattern;
  m.sees_other = t.sees_other;
  m.first_sighting_s = t.first_sighting_s;
  m.turn_rate_cmd = t.turn_rate_cmd_rps;
  m.max_turn_rate_jump = t.max_turn_rate_jump_rps;
  m.frames_accepted = t.counters.accepted;
  m.frames_rejected = t.counters.rejected;
  m.frames_foreign = t.counters.foreign;
  m.frames_repeated = t.counters.repeated;
  m.frames_stale = t.counters.stale;
  m.num_tasks = static_cast<int16_t>(t.tasks.size());
  for (const TaskStatus& s : t.tasks) {
    m.task_names.push_back(s.name);
    m.task_period_s.push_back(s.period_s);
    m.task_last_run_us.push_back(s.last_run_us);
    m.task_max_run_us.push_back(s.max_run_us);
    m.task_runs.push_back(s.runs);
    m.task_overruns.push_back(s.overruns);
  }
  lcm_->publish(telemetry_channel_, &m);
}

void LcmDriver::PublishBelief() {
  const AgentState& s = fw_.state();
  const OccupancyGrid& g = s.belief;
  pe::belief_map_t m = EncodeBelief(g);
  m.nonce = s.frame.nonce;
  m.utime = s.frame.utime_us;
  m.robot_id = fw_.config().robot_id;
  lcm_->publish(belief_channel_, &m);
}

int LcmDriver::Run(const std::function<bool()>& should_stop) {
  Info("listening on SENSORS_" + fw_.config().robot_id +
       (options_.lcm_url.empty() ? std::string() : " at " + options_.lcm_url) +
       (options_.monitor ? "" : "; no TELEMETRY/BELIEF on the bus (--monitor publishes them)"));
  int code = 0;
  while (!should_stop()) {
    int got = lcm_->handleTimeout(kPollMs);
    // Drain what has queued up (frames that came while the last one was served) so that the
    // answer is to the newest frame: an agent slower than a tick otherwise answered older and
    // older frames. In lockstep one frame waits at a time, so nothing changes there.
    while (got > 0) got = lcm_->handleTimeout(0);
    if (got < 0) {
      // A signal interrupts the wait: not a failure.
      if (errno == EINTR || should_stop()) continue;
      std::cerr << "pe_agent " << fw_.config().robot_id << ": LCM failed while receiving\n";
      code = 1;
      break;
    }
    if (pending_) ServePending();
    const WatchdogAction action = watchdog_.Poll(MonotonicS());
    if (action == WatchdogAction::kStopMotors) {
      if (fw_.config().watchdog.stop_on_silence) Publish(fw_.StopCommand());
      if (!stop_reported_) {
        Info("no sensor frames for " + std::to_string(fw_.config().watchdog.frame_timeout_s) +
             " s: motors stopped");
      }
      stop_reported_ = true;
    } else if (action == WatchdogAction::kExit) {
      Info(watchdog_.ExitReason() + "; exiting");
      break;
    }
  }
  if (fw_.last_command()) Publish(fw_.StopCommand());
  const FrameCounters& c = fw_.counters();
  Info("frames accepted " + std::to_string(c.accepted) + ", repeated " +
       std::to_string(c.repeated) + ", stale " + std::to_string(c.stale) + ", foreign " +
       std::to_string(c.foreign) + ", rejected " + std::to_string(c.rejected) + ", superseded " +
       std::to_string(c.superseded));
  return code;
}

}  // namespace pe::agent
