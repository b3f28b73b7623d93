#include "agent/config.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>

#include "common/yaml_fields.hpp"

namespace pe::agent {
namespace {

constexpr double kTiny = 1e-9;  // lower bound for "strictly positive" settings

RangeSensorConfig ReadRange(const YamlView& v, const std::string& key,
                            const RangeSensorConfig& fallback) {
  if (!v.Has(key)) return fallback;
  const YamlView s = v.Child(key);
  return {s.Double("angle_deg", -180.0, 180.0, fallback.angle_deg),
          s.Double("max_m", kTiny, 10.0, fallback.max_m)};
}

std::uint64_t ReadSeed(const YamlView& v, std::uint64_t fallback) {
  if (!v.Has("seed")) return fallback;
  const std::string text = v.String("seed");
  try {
    std::size_t used = 0;
    if (!text.empty() && text[0] == '-') throw std::invalid_argument("negative");
    const unsigned long long value = std::stoull(text, &used, 10);
    if (used != text.size()) throw std::invalid_argument("trailing");
    return value;
  } catch (const std::exception&) {
    v.Fail("seed", "expected an unsigned 64-bit integer, got '" + text + "'");
  }
}

double ReadRate(const YamlView& t, const std::string& key, double fallback) {
  return t.Double(key, kTiny, 1000.0, fallback);
}

AgentConfig FromView(const YamlView& root) {
  AgentConfig c;
  const YamlView robot = root.Child("robot");
  c.robot_id = robot.String("id");
  if (c.robot_id.empty()) robot.Fail("id", "must not be empty");
  c.role = ParseRole(robot.String("role"), robot.Where("role"));
  c.footprint.length_m = robot.Double("length_m", kTiny, 5.0, c.footprint.length_m);
  c.footprint.base_m = robot.Double("base_m", kTiny, 5.0, c.footprint.base_m);
  c.max_wheel_speed_mps = robot.Double("max_wheel_speed_mps", kTiny, 20.0, c.max_wheel_speed_mps);

  if (root.Has("sensors")) {
    const YamlView s = root.Child("sensors");
    c.range_sensors[0] = ReadRange(s, "range_centre", c.range_sensors[0]);
    c.range_sensors[1] = ReadRange(s, "range_left", c.range_sensors[1]);
    c.range_sensors[2] = ReadRange(s, "range_right", c.range_sensors[2]);
    c.vision.fov_deg = s.Double("vision_fov_deg", kTiny, 360.0, c.vision.fov_deg);
    c.vision.rays = s.Int("vision_rays", 1, 4096, c.vision.rays);
    c.vision.range_m = s.Double("vision_range_m", kTiny, 100.0, c.vision.range_m);
  }
  if (root.Has("world")) {
    const YamlView w = root.Child("world");
    c.world.width_m = w.Double("width_m", kTiny, 1000.0, c.world.width_m);
    c.world.height_m = w.Double("height_m", kTiny, 1000.0, c.world.height_m);
    c.world.resolution_m = w.Double("resolution_m", 0.001, 1.0, c.world.resolution_m);
    c.world.origin_x_m = w.Double("origin_x_m", -1e4, 1e4, c.world.origin_x_m);
    c.world.origin_y_m = w.Double("origin_y_m", -1e4, 1e4, c.world.origin_y_m);
    if (c.world.width_m / c.world.resolution_m > 20000.0 ||
        c.world.height_m / c.world.resolution_m > 20000.0) {
      w.Fail("resolution_m", "gives a grid wider than 20000 cells");
    }
  }
  if (root.Has("goal")) {
    if (c.role == Role::kPursuer) {
      root.Fail("goal", "the pursuer does not know the evader's goal; remove this block");
    }
    const YamlView g = root.Child("goal");
    GoalConfig goal;
    goal.x_m = g.Double("x_m", -1e4, 1e4);
    goal.y_m = g.Double("y_m", -1e4, 1e4);
    goal.radius_m = g.Double("radius_m", kTiny, 100.0, goal.radius_m);
    c.goal = goal;
  } else if (c.role == Role::kEvader) {
    root.Fail("goal", "missing required field (the evader must know its goal)");
  }
  if (root.Has("timing")) {
    const YamlView t = root.Child("timing");
    TimingConfig& r = c.timing;
    r.tick_hz = ReadRate(t, "tick_hz", r.tick_hz);
    r.sensing_hz = ReadRate(t, "sensing_hz", r.sensing_hz);
    r.mapping_hz = ReadRate(t, "mapping_hz", r.mapping_hz);
    r.behaviour_hz = ReadRate(t, "behaviour_hz", r.behaviour_hz);
    r.planner_hz = ReadRate(t, "planner_hz", r.planner_hz);
    r.motor_hz = ReadRate(t, "motor_hz", r.motor_hz);
    r.telemetry_hz = ReadRate(t, "telemetry_hz", r.telemetry_hz);
    r.belief_hz = ReadRate(t, "belief_hz", r.belief_hz);
  }
  c.seed = ReadSeed(root, c.seed);
  if (root.Has("planner")) {
    const YamlView p = root.Child("planner");
    planner::PlannerSettings& lib = c.planner.settings;
    for (const planner::PlannerIntField& f : planner::PlannerIntFields()) {
      lib.*f.member = p.Int(f.name, f.min, f.max, lib.*f.member);
    }
    for (const planner::PlannerDoubleField& f : planner::PlannerDoubleFields()) {
      lib.*f.member = p.Double(f.name, f.min, f.max, lib.*f.member);
    }
    c.planner.cycles_per_tick = p.Int("cycles_per_tick", 0, 1000000, c.planner.cycles_per_tick);
    c.planner.time_budget_ms = p.Double("time_budget_ms", 0.0, 1000.0, c.planner.time_budget_ms);
    if (p.Has("budget")) {
      const std::string b = p.String("budget");
      if (b == "cycles") {
        c.planner.budget = PlannerBudget::kCycles;
      } else if (b == "time") {
        c.planner.budget = PlannerBudget::kTime;
      } else {
        p.Fail("budget", "expected 'cycles' or 'time', got '" + b + "'");
      }
    }
    c.planner.flee_weight = p.Double("flee_weight", 0.0, 100.0, c.planner.flee_weight);
    c.planner.flee_horizon_m = p.Double("flee_horizon_m", kTiny, 50.0, c.planner.flee_horizon_m);
    c.planner.unreachable_after_s =
        p.Double("unreachable_after_s", kTiny, 600.0, c.planner.unreachable_after_s);
  }
  if (root.Has("control")) {
    const YamlView k = root.Child("control");
    c.control.lookahead_m = k.Double("lookahead_m", kTiny, 10.0, c.control.lookahead_m);
    c.control.stuck_window_s = k.Double("stuck_window_s", kTiny, 600.0, c.control.stuck_window_s);
    c.control.stuck_distance_m =
        k.Double("stuck_distance_m", 0.0, 100.0, c.control.stuck_distance_m);
    c.control.random_walk_s = k.Double("random_walk_s", kTiny, 600.0, c.control.random_walk_s);
    c.control.circle_radius_m = k.Double("circle_radius_m", 0.2, 100.0, c.control.circle_radius_m);
    c.control.turn_accel_rps2 = k.Double("turn_accel_rps2", kTiny, 1e4, c.control.turn_accel_rps2);
    c.control.blocked_reflex = k.Bool("blocked_reflex", c.control.blocked_reflex);
  }
  if (root.Has("behaviour")) {
    const YamlView b = root.Child("behaviour");
    BehaviourConfig& r = c.behaviour;
    r.prediction = b.Bool("prediction", r.prediction);
    r.smart_seeding = b.Bool("smart_seeding", r.smart_seeding);
    r.intercept = b.Bool("intercept", r.intercept);
    r.flee = b.Bool("flee", r.flee);
    r.evade = b.Bool("evade", r.evade);
    r.explore_seeds = b.Int("explore_seeds", 1, 4096, r.explore_seeds);
    r.seed_rays = b.Int("seed_rays", 4, 3600, r.seed_rays);
    r.seed_range_m = b.Double("seed_range_m", kTiny, 100.0, r.seed_range_m);
    r.smart_seeds = b.Int("smart_seeds", 1, 4096, r.smart_seeds);
    r.smart_radius_m = b.Double("smart_radius_m", kTiny, 10.0, r.smart_radius_m);
    r.track_window_s = b.Double("track_window_s", kTiny, 30.0, r.track_window_s);
    r.prediction_min_time_s =
        b.Double("prediction_min_time_s", kTiny, 10.0, r.prediction_min_time_s);
    r.rechoose_hz = b.Double("rechoose_hz", kTiny, 20.0, r.rechoose_hz);
    r.sight_lost_s = b.Double("sight_lost_s", 0.0, 5.0, r.sight_lost_s);
    r.smart_seeding_timeout_s =
        b.Double("smart_seeding_timeout_s", kTiny, 120.0, r.smart_seeding_timeout_s);
    r.resume_after_s = b.Double("resume_after_s", kTiny, 120.0, r.resume_after_s);
    r.evade_radius_m = b.Double("evade_radius_m", 0.0, 100.0, r.evade_radius_m);
    r.unknown_weight = b.Double("unknown_weight", 0.0, 10.0, r.unknown_weight);
    r.explore_min_hop_m = b.Double("explore_min_hop_m", 0.0, 100.0, r.explore_min_hop_m);
    r.score_change = b.Double("score_change", kTiny, 1.0, r.score_change);
    r.keep_margin = b.Double("keep_margin", 0.0, 1.0, r.keep_margin);
    if (b.Has("pursuer_kind")) {
      const std::string k = b.String("pursuer_kind");
      if (k == "paper") {
        r.pursuer_kind = PursuerKind::kPaper;
      } else if (k == "naive") {
        r.pursuer_kind = PursuerKind::kNaive;
      } else {
        b.Fail("pursuer_kind", "expected 'paper' or 'naive', got '" + k + "'");
      }
    }
    if (b.Has("evader_intent")) {
      const std::string k = b.String("evader_intent");
      if (k == "goal") {
        r.evader_intent = EvaderIntent::kGoal;
      } else if (k == "survive") {
        r.evader_intent = EvaderIntent::kSurvive;
      } else {
        b.Fail("evader_intent", "expected 'goal' or 'survive', got '" + k + "'");
      }
    }
    if (b.Has("evader_kind")) {
      const std::string k = b.String("evader_kind");
      if (k == "paper") {
        r.evader_kind = EvaderKind::kPaper;
      } else if (k == "direct") {
        r.evader_kind = EvaderKind::kDirect;
      } else {
        b.Fail("evader_kind", "expected 'paper' or 'direct', got '" + k + "'");
      }
    }
  }
  if (root.Has("watchdog")) {
    const YamlView d = root.Child("watchdog");
    WatchdogConfig& w = c.watchdog;
    w.frame_timeout_s = d.Double("frame_timeout_s", kTiny, 600.0, w.frame_timeout_s);
    w.exit_after_silence_s =
        d.Double("exit_after_silence_s", kTiny, 86400.0, w.exit_after_silence_s);
    w.startup_timeout_s = d.Double("startup_timeout_s", kTiny, 86400.0, w.startup_timeout_s);
    w.stop_on_silence = d.Bool("stop_on_silence", w.stop_on_silence);
  }
  root.RejectUnknownKeys();
  return c;
}

}  // namespace

std::string RoleName(Role role) { return role == Role::kPursuer ? "pursuer" : "evader"; }

std::string BudgetName(PlannerBudget budget) {
  return budget == PlannerBudget::kCycles ? "cycles" : "time";
}

std::string PursuerKindName(PursuerKind kind) {
  return kind == PursuerKind::kPaper ? "paper" : "naive";
}

std::string EvaderIntentName(EvaderIntent intent) {
  return intent == EvaderIntent::kGoal ? "goal" : "survive";
}

std::string EvaderKindName(EvaderKind kind) {
  return kind == EvaderKind::kPaper ? "paper" : "direct";
}

Role ParseRole(const std::string& name, const std::string& where) {
  if (name == "pursuer") return Role::kPursuer;
  if (name == "evader") return Role::kEvader;
  throw InputError(where + ": expected 'pursuer' or 'evader', got '" + name + "'");
}

AgentConfig LoadAgentConfig(const std::string& file) { return FromView(YamlView::LoadFile(file)); }

AgentConfig ParseAgentConfig(const std::string& yaml_text, const std::string& file) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": not valid YAML: " + e.what());
  }
  if (!node.IsMap()) throw InputError(file + ": expected a YAML mapping at the top level");
  return FromView(YamlView(node, file));
}

std::string AgentConfigToYaml(const AgentConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << c.robot_id;
  out << YAML::Key << "role" << YAML::Value << RoleName(c.role);
  out << YAML::Key << "length_m" << YAML::Value << c.footprint.length_m;
  out << YAML::Key << "base_m" << YAML::Value << c.footprint.base_m;
  out << YAML::Key << "max_wheel_speed_mps" << YAML::Value << c.max_wheel_speed_mps;
  out << YAML::EndMap;

  out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  const char* names[3] = {"range_centre", "range_left", "range_right"};
  for (int i = 0; i < 3; ++i) {
    out << YAML::Key << names[i] << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "angle_deg" << YAML::Value << c.range_sensors[i].angle_deg;
    out << YAML::Key << "max_m" << YAML::Value << c.range_sensors[i].max_m;
    out << YAML::EndMap;
  }
  out << YAML::Key << "vision_fov_deg" << YAML::Value << c.vision.fov_deg;
  out << YAML::Key << "vision_rays" << YAML::Value << c.vision.rays;
  out << YAML::Key << "vision_range_m" << YAML::Value << c.vision.range_m;
  out << YAML::EndMap;

  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "width_m" << YAML::Value << c.world.width_m;
  out << YAML::Key << "height_m" << YAML::Value << c.world.height_m;
  out << YAML::Key << "resolution_m" << YAML::Value << c.world.resolution_m;
  out << YAML::Key << "origin_x_m" << YAML::Value << c.world.origin_x_m;
  out << YAML::Key << "origin_y_m" << YAML::Value << c.world.origin_y_m;
  out << YAML::EndMap;

  if (c.goal) {
    out << YAML::Key << "goal" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "x_m" << YAML::Value << c.goal->x_m;
    out << YAML::Key << "y_m" << YAML::Value << c.goal->y_m;
    out << YAML::Key << "radius_m" << YAML::Value << c.goal->radius_m;
    out << YAML::EndMap;
  }

  const TimingConfig& t = c.timing;
  out << YAML::Key << "timing" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "tick_hz" << YAML::Value << t.tick_hz;
  out << YAML::Key << "sensing_hz" << YAML::Value << t.sensing_hz;
  out << YAML::Key << "mapping_hz" << YAML::Value << t.mapping_hz;
  out << YAML::Key << "behaviour_hz" << YAML::Value << t.behaviour_hz;
  out << YAML::Key << "planner_hz" << YAML::Value << t.planner_hz;
  out << YAML::Key << "motor_hz" << YAML::Value << t.motor_hz;
  out << YAML::Key << "telemetry_hz" << YAML::Value << t.telemetry_hz;
  out << YAML::Key << "belief_hz" << YAML::Value << t.belief_hz;
  out << YAML::EndMap;

  out << YAML::Key << "seed" << YAML::Value << std::to_string(c.seed);

  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
  for (const planner::PlannerIntField& f : planner::PlannerIntFields()) {
    out << YAML::Key << f.name << YAML::Value << c.planner.settings.*f.member;
  }
  for (const planner::PlannerDoubleField& f : planner::PlannerDoubleFields()) {
    out << YAML::Key << f.name << YAML::Value << c.planner.settings.*f.member;
  }
  out << YAML::Key << "cycles_per_tick" << YAML::Value << c.planner.cycles_per_tick;
  out << YAML::Key << "time_budget_ms" << YAML::Value << c.planner.time_budget_ms;
  out << YAML::Key << "budget" << YAML::Value << BudgetName(c.planner.budget);
  out << YAML::Key << "flee_weight" << YAML::Value << c.planner.flee_weight;
  out << YAML::Key << "flee_horizon_m" << YAML::Value << c.planner.flee_horizon_m;
  out << YAML::Key << "unreachable_after_s" << YAML::Value << c.planner.unreachable_after_s;
  out << YAML::EndMap;

  out << YAML::Key << "control" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "lookahead_m" << YAML::Value << c.control.lookahead_m;
  out << YAML::Key << "stuck_window_s" << YAML::Value << c.control.stuck_window_s;
  out << YAML::Key << "stuck_distance_m" << YAML::Value << c.control.stuck_distance_m;
  out << YAML::Key << "random_walk_s" << YAML::Value << c.control.random_walk_s;
  out << YAML::Key << "circle_radius_m" << YAML::Value << c.control.circle_radius_m;
  out << YAML::Key << "turn_accel_rps2" << YAML::Value << c.control.turn_accel_rps2;
  out << YAML::Key << "blocked_reflex" << YAML::Value << c.control.blocked_reflex;
  out << YAML::EndMap;

  const BehaviourConfig& b = c.behaviour;
  out << YAML::Key << "behaviour" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "prediction" << YAML::Value << b.prediction;
  out << YAML::Key << "smart_seeding" << YAML::Value << b.smart_seeding;
  out << YAML::Key << "intercept" << YAML::Value << b.intercept;
  out << YAML::Key << "flee" << YAML::Value << b.flee;
  out << YAML::Key << "evade" << YAML::Value << b.evade;
  out << YAML::Key << "explore_seeds" << YAML::Value << b.explore_seeds;
  out << YAML::Key << "seed_rays" << YAML::Value << b.seed_rays;
  out << YAML::Key << "seed_range_m" << YAML::Value << b.seed_range_m;
  out << YAML::Key << "smart_seeds" << YAML::Value << b.smart_seeds;
  out << YAML::Key << "smart_radius_m" << YAML::Value << b.smart_radius_m;
  out << YAML::Key << "track_window_s" << YAML::Value << b.track_window_s;
  out << YAML::Key << "prediction_min_time_s" << YAML::Value << b.prediction_min_time_s;
  out << YAML::Key << "rechoose_hz" << YAML::Value << b.rechoose_hz;
  out << YAML::Key << "sight_lost_s" << YAML::Value << b.sight_lost_s;
  out << YAML::Key << "smart_seeding_timeout_s" << YAML::Value << b.smart_seeding_timeout_s;
  out << YAML::Key << "resume_after_s" << YAML::Value << b.resume_after_s;
  out << YAML::Key << "evade_radius_m" << YAML::Value << b.evade_radius_m;
  out << YAML::Key << "unknown_weight" << YAML::Value << b.unknown_weight;
  out << YAML::Key << "explore_min_hop_m" << YAML::Value << b.explore_min_hop_m;
  out << YAML::Key << "score_change" << YAML::Value << b.score_change;
  out << YAML::Key << "keep_margin" << YAML::Value << b.keep_margin;
  out << YAML::Key << "pursuer_kind" << YAML::Value << PursuerKindName(b.pursuer_kind);
  out << YAML::Key << "evader_intent" << YAML::Value << EvaderIntentName(b.evader_intent);
  out << YAML::Key << "evader_kind" << YAML::Value << EvaderKindName(b.evader_kind);
  out << YAML::EndMap;

  out << YAML::Key << "watchdog" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "frame_timeout_s" << YAML::Value << c.watchdog.frame_timeout_s;
  out << YAML::Key << "exit_after_silence_s" << YAML::Value << c.watchdog.exit_after_silence_s;
  out << YAML::Key << "startup_timeout_s" << YAML::Value << c.watchdog.startup_timeout_s;
  out << YAML::Key << "stop_on_silence" << YAML::Value << c.watchdog.stop_on_silence;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveAgentConfig(const AgentConfig& config, const std::string& file) {
  std::ofstream f(file);
  if (!f) throw InputError(file + ": cannot open for writing");
  f << AgentConfigToYaml(config);
  if (!f) throw InputError(file + ": write failed");
}

}  // namespace pe::agent
