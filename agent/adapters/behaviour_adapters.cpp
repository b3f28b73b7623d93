#include "agent/adapters/behaviour_adapters.hpp"

#include "common/input_error.hpp"

namespace pe::agent {
namespace {

// Seed offsets so that each layer's stream differs from the other seeded parts.
constexpr std::uint64_t kPursuerSalt = 0x7075727375657200ULL;
constexpr std::uint64_t kEvaderSalt = 0x6576616465720000ULL;

behaviour::SeedSettings SeedSettingsFor(const AgentConfig& c) {
  behaviour::SeedSettings s;
  s.num_seeds = c.behaviour.explore_seeds;
  s.rays = c.behaviour.seed_rays;
  s.max_range_m = c.behaviour.seed_range_m;
  // The robot must fit at a seed in any heading, and pass gaps as wide as its base.
  s.seed_clearance_m = c.footprint.circumradius_m();
  s.passage_clearance_m = 0.5 * c.footprint.base_m;
  s.start_radius_m = c.footprint.circumradius_m();
  return s;
}

Vec2 GoalOf(const AgentConfig& c) {
  if (!c.goal) throw InputError("goal: missing required field (the evader must know its goal)");
  return {c.goal->x_m, c.goal->y_m};
}

BehaviourDecision ToDecision(const behaviour::BehaviourOutput& out) {
  BehaviourDecision d;
  d.mode = std::string(out.mode_name);
  d.goal = out.goal;
  d.flee = out.flee;
  d.threat = out.threat;
  d.random_walk = out.random_walk;
  d.hold = out.hold;
  return d;
}

// The layer's view of this step (the other robot's sighting of class `wanted` in this frame).
behaviour::BehaviourInput LayerInput(const BehaviourInput& in, RobotClass wanted) {
  return {in.now_s,
          in.pose,
          in.belief,
          SightingNow(in, wanted),
          in.stuck,
          in.target_reached,
          in.target_unreachable};
}

// Final approach: the range sensors cannot tell the evader from a wall, and Algorithm 2 would
// turn the pursuer away from the robot it is about to touch (seen: an evader parked in a corner
// never caught).
void FinalApproach(const behaviour::BehaviourInput& bin, bool pursuing, double approach_m,
                   BehaviourDecision& d) {
  if (bin.other_seen && pursuing && (*bin.other_seen - bin.pose.position()).norm() < approach_m) {
    d.avoid_obstacles = false;
  }
}

double ApproachM(const AgentConfig& c) {
  return c.footprint.length_m + c.range_sensors[kRangeLeft].max_m;
}

}  // namespace

behaviour::PursuerSettings PursuerSettingsFor(const AgentConfig& c) {
  behaviour::PursuerSettings s;
  const BehaviourConfig& b = c.behaviour;
  s.seeds = SeedSettingsFor(c);
  s.smart.num_seeds = b.smart_seeds;
  s.smart.radius_m = b.smart_radius_m;
  s.prediction.window_s = b.track_window_s;
  s.prediction.min_time_s = b.prediction_min_time_s;
  s.rechoose_hz = b.rechoose_hz;
  s.sight_lost_s = b.sight_lost_s;
  s.smart_seeding_timeout_s = b.smart_seeding_timeout_s;
  s.unknown_weight = b.unknown_weight;
  s.explore_min_hop_m = b.explore_min_hop_m;
  s.score_change = b.score_change;
  s.keep_margin = b.keep_margin;
  s.random_walk_s = c.control.random_walk_s;
  s.seed = c.seed ^ kPursuerSalt;
  s.use_prediction = b.prediction;
  s.smart_seeding = b.smart_seeding;
  s.intercept = b.intercept;
  s.own_speed_mps = c.max_wheel_speed_mps;
  return s;
}

behaviour::EvaderSettings EvaderSettingsFor(const AgentConfig& c) {
  behaviour::EvaderSettings s;
  const BehaviourConfig& b = c.behaviour;
  s.seeds = SeedSettingsFor(c);
  s.evade_radius_m = b.evade_radius_m;
  s.resume_after_s = b.resume_after_s;
  s.score_change = b.score_change;
  s.keep_margin = b.keep_margin;
  s.sight_lost_s = b.sight_lost_s;
  s.rechoose_hz = b.rechoose_hz;
  s.random_walk_s = c.control.random_walk_s;
  s.seed = c.seed ^ kEvaderSalt;
  s.flee = b.flee;
  s.evade = b.evade;
  s.pursuer_speed_mps = c.max_wheel_speed_mps;
  s.survive = b.evader_intent == EvaderIntent::kSurvive;
  return s;
}

behaviour::NaivePursuerSettings NaivePursuerSettingsFor(const AgentConfig& c) {
  behaviour::NaivePursuerSettings s;
  s.seeds = SeedSettingsFor(c);
  s.rechoose_hz = c.behaviour.rechoose_hz;
  s.sight_lost_s = c.behaviour.sight_lost_s;
  s.random_walk_s = c.control.random_walk_s;
  s.seed = c.seed ^ kPursuerSalt;
  return s;
}

behaviour::DirectEvaderSettings DirectEvaderSettingsFor(const AgentConfig& c) {
  behaviour::DirectEvaderSettings s;
  s.random_walk_s = c.control.random_walk_s;
  s.world_min = Vec2(c.world.origin_x_m, c.world.origin_y_m);
  s.world_max = s.world_min + Vec2(c.world.width_m, c.world.height_m);
  s.margin_m = c.footprint.circumradius_m();
  return s;
}

std::optional<Vec2> SightingNow(const BehaviourInput& in, RobotClass wanted) {
  if (!in.sees_other) return std::nullopt;
  // The history is in time order: this frame's sightings are at its end.
  for (auto it = in.sightings.rbegin(); it != in.sightings.rend() && it->t_s == in.now_s; ++it) {
    if (it->robot_class == wanted || it->robot_class == RobotClass::kNone) return it->position;
  }
  return std::nullopt;
}

PursuerAdapter::PursuerAdapter(const AgentConfig& config)
    : layer_(PursuerSettingsFor(config)), approach_m_(ApproachM(config)) {}

std::vector<std::string> PursuerAdapter::ModeNames() const {
  return {layer_.ModeNames().begin(), layer_.ModeNames().end()};
}

BehaviourDecision PursuerAdapter::Decide(const BehaviourInput& in) {
  const behaviour::BehaviourInput bin = LayerInput(in, RobotClass::kEvader);
  const behaviour::BehaviourOutput out = layer_.Step(bin);
  BehaviourDecision d = ToDecision(out);
  FinalApproach(bin, out.mode == static_cast<int>(behaviour::PursuerMode::kPursue), approach_m_, d);
  if (out.prediction) {
    const behaviour::Prediction& p = *out.prediction;
    d.prediction = p.point;
    d.prediction_pattern = std::string(behaviour::PatternName(p.pattern));
    d.prediction_target_t_s = in.now_s + (p.speed_mps > 1e-9 ? p.distance_m / p.speed_mps : 0.0);
  }
  return d;
}

NaivePursuerAdapter::NaivePursuerAdapter(const AgentConfig& config)
    : layer_(NaivePursuerSettingsFor(config)), approach_m_(ApproachM(config)) {}

std::vector<std::string> NaivePursuerAdapter::ModeNames() const {
  return {layer_.ModeNames().begin(), layer_.ModeNames().end()};
}

BehaviourDecision NaivePursuerAdapter::Decide(const BehaviourInput& in) {
  const behaviour::BehaviourInput bin = LayerInput(in, RobotClass::kEvader);
  const behaviour::BehaviourOutput out = layer_.Step(bin);
  BehaviourDecision d = ToDecision(out);
  FinalApproach(bin, out.mode == static_cast<int>(behaviour::NaivePursuerMode::kPursue),
                approach_m_, d);
  return d;
}

EvaderAdapter::EvaderAdapter(const AgentConfig& config)
    : layer_(GoalOf(config), EvaderSettingsFor(config)) {}

std::vector<std::string> EvaderAdapter::ModeNames() const {
  return {layer_.ModeNames().begin(), layer_.ModeNames().end()};
}

BehaviourDecision EvaderAdapter::Decide(const BehaviourInput& in) {
  return ToDecision(layer_.Step(LayerInput(in, RobotClass::kPursuer)));
}

DirectEvaderAdapter::DirectEvaderAdapter(const AgentConfig& config)
    : layer_(config.behaviour.evader_intent == EvaderIntent::kSurvive
                 ? std::nullopt
                 : std::optional<Vec2>(GoalOf(config)),
             DirectEvaderSettingsFor(config)) {}

std::vector<std::string> DirectEvaderAdapter::ModeNames() const {
  return {layer_.ModeNames().begin(), layer_.ModeNames().end()};
}

BehaviourDecision DirectEvaderAdapter::Decide(const BehaviourInput& in) {
  return ToDecision(layer_.Step(LayerInput(in, RobotClass::kPursuer)));
}

}  // namespace pe::agent
