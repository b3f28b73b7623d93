#include "simulator/simulation.hpp"

#include <cmath>

#include "simulator/range_sensors.hpp"

namespace pe::sim {

Simulation::Simulation(const Scenario& scenario, const OccupancyGrid& grid, std::int64_t nonce)
    : scenario_(scenario),
      nonce_(nonce),
      world_(scenario, grid),
      rules_(scenario),
      scanner_(scenario.sensors) {
  for (const RobotSpec& r : scenario.robots) radii_.push_back(r.shape.circumradius_m());
  centres_.resize(scenario.robots.size());
  hit_robot_slot_.resize(scenario.robots.size());
}

std::int64_t Simulation::UtimeOf(std::int64_t tick) const {
  return std::llround(static_cast<double>(tick) * 1e6 / scenario_.tick_hz);
}

void Simulation::FillFrame(int robot, pe::sensor_frame_t& f) {
  const auto ri = static_cast<std::size_t>(robot);
  const RobotSpec& spec = scenario_.robots[ri];
  const RobotState& st = world_.robot(robot);
  for (int j = 0; j < world_.num_robots(); ++j) {
    centres_[static_cast<std::size_t>(j)] = world_.robot(j).pose.position();
  }
  const RobotTargets targets{&world_.footprints(), &centres_, &radii_};

  f.nonce = nonce_;
  f.utime = utime();
  f.tick = tick_;
  f.robot_id = spec.id;
  f.x = st.pose.x;
  f.y = st.pose.y;
  f.theta = st.pose.theta;
  const std::array<double, 3> ranges =
      SenseRanges(world_.caster(), targets, robot, st.pose, spec.shape, scenario_.sensors);
  for (int i = 0; i < 3; ++i) {
    f.range_angle[i] = scenario_.sensors.range_angles_rad[i];
    f.range_distance[i] = ranges[i];
    f.range_max[i] = scenario_.sensors.range_max_m[i];
  }

  scanner_.Scan(world_.caster(), targets, robot, st.pose, hits_);
  const std::size_t n = hits_.size();
  f.num_rays = static_cast<std::int16_t>(n);
  f.ray_angle.resize(n);
  f.ray_distance.resize(n);
  f.ray_hit.resize(n);
  f.ray_class.resize(n);
  f.ray_robot.resize(n);
  f.robot_ids.clear();
  std::fill(hit_robot_slot_.begin(), hit_robot_slot_.end(), -1);
  const std::vector<double>& angles = scanner_.angles_rad();
  for (std::size_t i = 0; i < n; ++i) {
    const RayHit& h = hits_[i];
    f.ray_angle[i] = static_cast<float>(angles[i]);
    f.ray_distance[i] = static_cast<float>(h.distance_m);
    f.ray_hit[i] = static_cast<std::int8_t>(h.kind);
    if (h.kind == HitKind::kRobot) {
      const auto j = static_cast<std::size_t>(h.robot);
      if (hit_robot_slot_[j] < 0) {
        hit_robot_slot_[j] = static_cast<int>(f.robot_ids.size());
        f.robot_ids.push_back(scenario_.robots[j].id);
      }
      // Copied through a local: the generated constants have no out-of-line definition.
      const std::int8_t cls = scenario_.robots[j].role == Role::kPursuer
                                  ? std::int8_t{pe::sensor_frame_t::CLASS_PURSUER}
                                  : std::int8_t{pe::sensor_frame_t::CLASS_EVADER};
      f.ray_class[i] = cls;
      f.ray_robot[i] = static_cast<std::int16_t>(hit_robot_slot_[j]);
    } else {
      f.ray_class[i] = pe::sensor_frame_t::CLASS_NONE;
      f.ray_robot[i] = -1;
    }
  }
  f.num_robot_ids = static_cast<std::int16_t>(f.robot_ids.size());
  f.vision_range = scanner_.range_m();
  digest_.AddFrame(f);
}

void Simulation::Step(const std::vector<WheelCommand>& commands) {
  if (state_.over()) return;
  digest_.AddCommands(tick_, commands);
  for (int i = 0; i < world_.num_robots(); ++i) {
    world_.SetCommand(i, commands[static_cast<std::size_t>(i)]);
  }
  const double dt = scenario_.tick_s() / scenario_.physics_substeps;
  for (int s = 0; s < scenario_.physics_substeps && !state_.over(); ++s) {
    const bool captured = world_.Substep(dt);
    rules_.AfterSubstep(world_, captured, state_);
  }
  ++tick_;
  rules_.AfterTick(elapsed_s(), state_);
  FillTruth(digest_truth_);  // reused: no allocation per tick after the first
  digest_.AddTruth(digest_truth_);
}

void Simulation::Abort(const std::string& reason) {
  if (state_.over()) return;
  state_.outcome = Outcome::kAborted;
  state_.reason = reason;
}

void Simulation::FillTruth(pe::world_state_t& msg) const {
  msg.nonce = nonce_;
  msg.utime = utime();
  msg.tick = tick_ - 1;
  msg.num_robots = static_cast<std::int16_t>(world_.num_robots());
  msg.robots.resize(static_cast<std::size_t>(world_.num_robots()));
  for (int i = 0; i < world_.num_robots(); ++i) {
    const RobotState& st = world_.robot(i);
    const RobotSpec& spec = scenario_.robots[static_cast<std::size_t>(i)];
    pe::robot_state_t& r = msg.robots[static_cast<std::size_t>(i)];
    r.robot_id = spec.id;
    r.role = RoleName(spec.role);
    r.x = st.pose.x;
    r.y = st.pose.y;
    r.theta = st.pose.theta;
    r.left_mps = st.wheels.left_mps;
    r.right_mps = st.wheels.right_mps;
    r.blocked = st.blocked;
    r.distance_travelled_m = st.distance_travelled_m;
  }
}

void Simulation::FillStatus(const LinkCounters& c, pe::episode_status_t& msg) const {
  msg.nonce = nonce_;
  msg.utime = utime();
  msg.tick = tick_;
  msg.state = static_cast<std::int8_t>(state_.outcome);
  msg.outcome = OutcomeName(state_.outcome);
  msg.reason = state_.reason;
  msg.elapsed_s = elapsed_s();
  msg.evader_goal_distance_m = rules_.EvaderGoalDistance(world_);
  msg.pursuer_evader_distance_m = rules_.PursuerEvaderDistance(world_);
  msg.frames_sent = c.frames_sent;
  msg.frames_resent = c.frames_resent;
  msg.commands_received = c.commands_received;
  msg.commands_rejected = c.commands_rejected;
}

}  // namespace pe::sim
