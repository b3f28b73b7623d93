#include "tools/pe_log/check.hpp"

#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <sstream>

#include "simulator/bus.hpp"
#include "simulator/kinematics.hpp"
#include "simulator/link.hpp"
#include "simulator/lockstep_clock.hpp"
#include "simulator/simulation.hpp"

namespace pe::logs {
namespace {

std::string Num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// What differs between two robot states, or "" when they are identical bit for bit.
std::string Differs(const pe::robot_state_t& logged, const pe::robot_state_t& sim) {
  const std::string& id = logged.robot_id;
  const auto field = [&](const char* name, double a, double b) -> std::string {
    if (a == b || (a != a && b != b)) return "";
    return id + "." + name + ": logged " + Num(a) + ", re-simulated " + Num(b);
  };
  if (logged.robot_id != sim.robot_id) {
    return "robot id: logged " + logged.robot_id + ", re-simulated " + sim.robot_id;
  }
  for (const std::string& d :
       {field("x", logged.x, sim.x), field("y", logged.y, sim.y),
        field("theta", logged.theta, sim.theta), field("left_mps", logged.left_mps, sim.left_mps),
        field("right_mps", logged.right_mps, sim.right_mps),
        field("blocked", logged.blocked, sim.blocked),
        field("distance_travelled_m", logged.distance_travelled_m, sim.distance_travelled_m)}) {
    if (!d.empty()) return d;
  }
  return "";
}

// Plays the logged commands to the lockstep clock and compares what it publishes.
class ReplayBus : public pe::sim::Bus {
 public:
  ReplayBus(const EpisodeLog& log, const Scenario& scenario, CheckResult& result)
      : result_(result) {
    for (const RobotSpec& r : scenario.robots) {
      std::map<std::int64_t, const pe::motor_command_t*> by_tick;
      if (const auto it = log.motors().find(r.id); it != log.motors().end()) {
        for (const pe::motor_command_t& m : it->second) {
          // The bridge rejects commands naming another robot; keep the first answer per tick.
          if (m.robot_id == r.id) by_tick.emplace(m.tick, &m);
        }
      }
      commands_.push_back(std::move(by_tick));
      ids_.push_back(r.id);
      max_mps_.push_back(r.max_wheel_speed_mps);
    }
    for (const pe::world_state_t& t : log.truth()) truth_.emplace(t.tick, &t);
  }

  // A command whose saturated wheel speeds are exactly the logged TRUTH's, or null.
  const pe::motor_command_t* Rebuild(std::size_t robot, const pe::sensor_frame_t& frame) {
    const auto it = truth_.find(frame.tick);
    if (it == truth_.end() || robot >= it->second->robots.size()) return nullptr;
    const pe::robot_state_t& st = it->second->robots[robot];
    const double max = max_mps_[robot];
    // The normalised value whose product with the maximum gives the logged speed bit for bit.
    const auto solve = [max](double mps) -> std::optional<double> {
      double c = mps / max;
      for (int step = 0; step < 8; ++step) {
        for (const double cand : {c, std::nextafter(c, 2.0), std::nextafter(c, -2.0)}) {
          if (pe::sim::Saturate({cand, 0.0}, max).left_mps == mps) return cand;
        }
        c = std::nextafter(c, mps > 0 ? 2.0 : -2.0);
      }
      return std::nullopt;
    };
    const std::optional<double> left = solve(st.left_mps), right = solve(st.right_mps);
    if (!left || !right) return nullptr;
    pe::motor_command_t& m = rebuilt_.emplace_back();
    m.nonce = frame.nonce;
    m.utime = frame.utime;
    m.tick = frame.tick;
    m.robot_id = ids_[robot];
    m.left = *left;
    m.right = *right;
    result_.rebuilt.push_back("tick " + std::to_string(frame.tick) + ": " + ids_[robot]);
    return &m;
  }

  void SetCommandHandler(CommandHandler handler) override { handler_ = std::move(handler); }

  void PublishFrame(int robot, const pe::sensor_frame_t& frame) override {
    const auto r = static_cast<std::size_t>(robot);
    const auto it = commands_[r].find(frame.tick);
    const pe::motor_command_t* cmd = it != commands_[r].end() ? it->second : nullptr;
    if (cmd == nullptr) {
      cmd = Rebuild(r, frame);
      if (cmd != nullptr) commands_[r].emplace(frame.tick, cmd);  // for resends of this frame
    }
    if (cmd == nullptr) {
      if (missing_tick_ < 0) {
        missing_tick_ = frame.tick;
        missing_robot_ = ids_[r];
      }
      return;
    }
    queue_.emplace_back(robot, cmd);
  }

  void PublishTruth(const pe::world_state_t& msg) override {
    ++result_.ticks_simulated;
    last_tick_ = msg.tick;
    const auto it = truth_.find(msg.tick);
    if (it == truth_.end()) {
      ++result_.ticks_without_truth;
      return;
    }
    const pe::world_state_t& logged = *it->second;
    std::string d;
    if (logged.robots.size() != msg.robots.size()) {
      d = "robot count: logged " + std::to_string(logged.robots.size()) + ", re-simulated " +
          std::to_string(msg.robots.size());
    } else if (logged.utime != msg.utime) {
      d = "utime: logged " + std::to_string(logged.utime) + ", re-simulated " +
          std::to_string(msg.utime);
    }
    for (std::size_t i = 0; d.empty() && i < msg.robots.size(); ++i) {
      d = Differs(logged.robots[i], msg.robots[i]);
    }
    if (!d.empty()) {
      result_.first_bad_tick = msg.tick;
      result_.difference = d;
      return;
    }
    ++result_.ticks_compared;
  }

  void PublishEpisode(const pe::episode_status_t&) override {}
  void PublishProvenance(const pe::provenance_t&) override {}

  bool Poll(std::chrono::microseconds) override {
    while (!queue_.empty()) {
      const auto [robot, msg] = queue_.front();
      queue_.pop_front();
      if (handler_) handler_(robot, msg);
    }
    // Stop at the first difference, or when the log has no command to answer a frame.
    return result_.first_bad_tick < 0 && missing_tick_ < 0;
  }

  std::int64_t missing_tick() const { return missing_tick_; }
  const std::string& missing_robot() const { return missing_robot_; }
  std::int64_t last_tick() const { return last_tick_; }
  const std::map<std::int64_t, const pe::world_state_t*>& truth() const { return truth_; }

 private:
  CheckResult& result_;
  std::vector<std::map<std::int64_t, const pe::motor_command_t*>> commands_;
  std::vector<std::string> ids_;
  std::vector<double> max_mps_;
  std::deque<pe::motor_command_t> rebuilt_;  // stable addresses
  std::map<std::int64_t, const pe::world_state_t*> truth_;
  std::deque<std::pair<int, const pe::motor_command_t*>> queue_;
  CommandHandler handler_;
  std::int64_t missing_tick_ = -1;
  std::string missing_robot_;
  std::int64_t last_tick_ = -1;
};

}  // namespace

CheckResult CheckEpisode(const EpisodeLog& log, const Scenario& scenario,
                         const OccupancyGrid& grid) {
  CheckResult result;
  const std::int64_t nonce = log.nonce().value_or(0);
  ReplayBus bus(log, scenario, result);
  pe::sim::Simulation sim(scenario, grid, nonce);
  pe::sim::Link link(bus, nonce, pe::sim::FaultOptions{}, scenario.seed);
  pe::sim::RunLockstep(sim, link, pe::sim::LockstepSettings{});

  if (result.first_bad_tick >= 0) return result;
  const pe::episode_status_t* final_status = log.FinalEpisode();
  if (bus.missing_tick() >= 0) {
    // An aborted episode ends at the tick that a robot did not answer: that is where it stops.
    if (final_status != nullptr && final_status->state == pe::episode_status_t::ABORTED &&
        final_status->tick == bus.missing_tick()) {
      result.note = "the episode was aborted at tick " + std::to_string(bus.missing_tick()) + " (" +
                    final_status->reason + ")";
    } else {
      result.first_bad_tick = bus.missing_tick();
      result.gap = true;
      result.difference = "the log has no MOTOR_" + bus.missing_robot() + " command for tick " +
                          std::to_string(bus.missing_tick()) +
                          " and no TRUTH to rebuild it from: cannot go on";
      return result;
    }
  }
  // Logged ground truth past the re-simulated end.
  if (!bus.truth().empty() && bus.truth().rbegin()->first > bus.last_tick()) {
    result.first_bad_tick = bus.last_tick() + 1;
    result.difference =
        "the log has TRUTH up to tick " + std::to_string(bus.truth().rbegin()->first) +
        ", the re-simulated episode ended after tick " + std::to_string(bus.last_tick());
    return result;
  }
  if (final_status == nullptr) {
    result.note = "the log has no final EPISODE message (cut short?)";
  } else if (bus.missing_tick() < 0) {
    const std::string sim_outcome = pe::sim::OutcomeName(sim.state().outcome);
    if (final_status->outcome != sim_outcome || final_status->tick != sim.tick()) {
      result.first_bad_tick = sim.tick();
      result.difference = "outcome: logged " + final_status->outcome + " at tick " +
                          std::to_string(final_status->tick) + ", re-simulated " + sim_outcome +
                          " at tick " + std::to_string(sim.tick());
      return result;
    }
  }
  result.match = true;
  return result;
}

}  // namespace pe::logs
