#include "agent/settings_schema.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/yaml_fields.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;

SettingRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
SettingRange Positive(double hi) { return {0.0, hi, true, false}; }  // (0, hi]

// A stateless accessor of one field, `expr` naming it in `c`.
#define PE_FIELD(expr) \
  [](AgentConfig & c) -> auto& { return expr; }

// The accessors only read through `get`; the one reference accessor serves both directions.
template <typename Ref>
auto& At(Ref ref, const AgentConfig& c) {
  return ref(const_cast<AgentConfig&>(c));
}

template <typename Ref>
Setting Real(std::string key, std::string unit, SettingRange range, double def, std::string note,
             std::string meaning, Ref ref) {
  Setting s;
  s.key = std::move(key);
  s.unit = std::move(unit);
  s.type = SettingType::kReal;
  s.range = range;
  s.default_value = def;
  s.default_note = std::move(note);
  s.meaning = std::move(meaning);
  s.get = [ref](const AgentConfig& c) { return SettingValue(At(ref, c)); };
  s.set = [ref](AgentConfig& c, const SettingValue& v) { ref(c) = std::get<double>(v); };
  return s;
}

template <typename Ref>
Setting Integer(std::string key, std::string unit, SettingRange range, int def, std::string meaning,
                Ref ref) {
  Setting s;
  s.key = std::move(key);
  s.unit = std::move(unit);
  s.type = SettingType::kInteger;
  s.range = range;
  s.default_value = static_cast<double>(def);
  s.meaning = std::move(meaning);
  s.get = [ref](const AgentConfig& c) { return SettingValue(static_cast<double>(At(ref, c))); };
  s.set = [ref](AgentConfig& c, const SettingValue& v) {
    ref(c) = static_cast<int>(std::get<double>(v));
  };
  return s;
}

template <typename Ref>
Setting Flag(std::string key, bool def, std::string meaning, Ref ref, std::string note = "") {
  Setting s;
  s.key = std::move(key);
  s.unit = "bool";
  s.type = SettingType::kFlag;
  s.default_value = def;
  s.default_note = std::move(note);
  s.meaning = std::move(meaning);
  s.get = [ref](const AgentConfig& c) { return SettingValue(static_cast<bool>(At(ref, c))); };
  s.set = [ref](AgentConfig& c, const SettingValue& v) { ref(c) = std::get<bool>(v); };
  return s;
}

// `choices` name the enum's values in declaration order.
template <typename Ref>
Setting Choice(std::string key, std::vector<std::string> choices, int def, std::string meaning,
               Ref ref) {
  Setting s;
  s.key = std::move(key);
  s.type = SettingType::kChoice;
  s.choices = choices;
  s.default_value = choices.at(static_cast<std::size_t>(def));
  s.meaning = std::move(meaning);
  s.get = [ref, choices](const AgentConfig& c) {
    return SettingValue(choices.at(static_cast<std::size_t>(At(ref, c))));
  };
  s.set = [ref, choices](AgentConfig& c, const SettingValue& v) {
    using Enum = std::remove_reference_t<decltype(ref(c))>;
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (choices[i] == std::get<std::string>(v)) ref(c) = static_cast<Enum>(i);
    }
  };
  return s;
}

Setting Required(Setting s, std::string note) {
  s.required = true;
  s.default_note = std::move(note);
  return s;
}

Setting WithRangeNote(Setting s, std::string note) {
  s.range_note = std::move(note);
  return s;
}

Setting PlannerLibrarySetting(const planner::PlannerField& f) {
  Setting s;
  s.key = std::string("planner.") + f.name;
  s.symbol = f.symbol;
  s.unit = f.unit;
  s.type = f.int_member ? SettingType::kInteger : SettingType::kReal;
  s.range = {f.min, f.max, false, f.max_open};
  s.default_value = f.default_value;
  s.meaning = f.meaning;
  s.planner_library = true;
  s.get = [f](const AgentConfig& c) { return SettingValue(f.Get(c.planner.settings)); };
  s.set = [f](AgentConfig& c, const SettingValue& v) {
    const double x = std::get<double>(v);
    if (f.int_member) {
      c.planner.settings.*f.int_member = static_cast<int>(x);
    } else {
      c.planner.settings.*f.double_member = x;
    }
  };
  return s;
}

std::vector<Setting> MakeSchema() {
  std::vector<Setting> v;
  Setting id;
  id.key = "robot.id";
  id.type = SettingType::kText;
  id.default_value = std::string();
  id.meaning = "robot id, channel suffix";
  id.get = [](const AgentConfig& c) { return SettingValue(c.robot_id); };
  id.set = [](AgentConfig& c, const SettingValue& x) { c.robot_id = std::get<std::string>(x); };
  v.push_back(Required(id, "required"));
  v.push_back(Required(Choice("robot.role", {"pursuer", "evader"}, 0, "role", PE_FIELD(c.role)),
                       "required"));
  v.push_back(Real("robot.length_m", "m", Positive(5), 18 * kIn, "(18 in)", "apex to base",
                   PE_FIELD(c.footprint.length_m)));
  v.push_back(Real("robot.base_m", "m", Positive(5), 12 * kIn, "(12 in)", "base width = wheel base",
                   PE_FIELD(c.footprint.base_m)));
  v.push_back(Real("robot.max_wheel_speed_mps", "m/s", Positive(20), 30 * kIn, "(30 in/s)",
                   "wheel speed at command 1", PE_FIELD(c.max_wheel_speed_mps)));

  v.push_back(Real("sensors.range_centre.angle_deg", "deg", Closed(-180, 180), 0, "",
                   "centre range sensor: mounting angle", PE_FIELD(c.range_sensors[0].angle_deg)));
  v.push_back(Real("sensors.range_centre.max_m", "m", Positive(10), 12 * kIn, "(12 in)",
                   "centre range sensor: range", PE_FIELD(c.range_sensors[0].max_m)));
  v.push_back(Real("sensors.range_left.angle_deg", "deg", Closed(-180, 180), 45, "",
                   "left range sensor: mounting angle", PE_FIELD(c.range_sensors[1].angle_deg)));
  v.push_back(Real("sensors.range_left.max_m", "m", Positive(10), 18 * kIn, "(18 in)",
                   "left range sensor: range", PE_FIELD(c.range_sensors[1].max_m)));
  v.push_back(Real("sensors.range_right.angle_deg", "deg", Closed(-180, 180), -45, "",
                   "right range sensor: mounting angle", PE_FIELD(c.range_sensors[2].angle_deg)));
  v.push_back(Real("sensors.range_right.max_m", "m", Positive(10), 18 * kIn, "(18 in)",
                   "right range sensor: range", PE_FIELD(c.range_sensors[2].max_m)));
  v.push_back(Real("sensors.vision_fov_deg", "deg", Positive(360), 360, "",
                   "vision field of view; frames with rays outside it are refused",
                   PE_FIELD(c.vision.fov_deg)));
  v.push_back(Integer("sensors.vision_rays", "rays", Closed(1, 4096), 180,
                      "rays per scan (frames must match)", PE_FIELD(c.vision.rays)));
  v.push_back(Real("sensors.vision_range_m", "m", Positive(100), 240 * kIn, "(240 in)",
                   "vision range", PE_FIELD(c.vision.range_m)));

  v.push_back(Real("world.width_m", "m", Positive(1000), 600 * kIn, "(600 in)",
                   "world width (its bounds, not its content)", PE_FIELD(c.world.width_m)));
  v.push_back(Real("world.height_m", "m", Positive(1000), 600 * kIn, "(600 in)",
                   "world height (its bounds, not its content)", PE_FIELD(c.world.height_m)));
  v.push_back(WithRangeNote(Real("world.resolution_m", "m", Closed(0.001, 1), kIn, "(1 in)",
                                 "belief cell size", PE_FIELD(c.world.resolution_m)),
                            "≤ 20000 cells a side"));
  v.push_back(Real("world.origin_x_m", "m", Closed(-1e4, 1e4), 0, "",
                   "x of the world's lower-left corner", PE_FIELD(c.world.origin_x_m)));
  v.push_back(Real("world.origin_y_m", "m", Closed(-1e4, 1e4), 0, "",
                   "y of the world's lower-left corner", PE_FIELD(c.world.origin_y_m)));

  const std::string goal_rule = "required for the evader, refused for the pursuer";
  v.push_back(Required(Real("goal.x_m", "m", Closed(-1e4, 1e4), 0, "", "x of the evader's goal",
                            PE_FIELD(c.goal.value().x_m)),
                       goal_rule));
  v.push_back(Required(Real("goal.y_m", "m", Closed(-1e4, 1e4), 0, "", "y of the evader's goal",
                            PE_FIELD(c.goal.value().y_m)),
                       goal_rule));
  v.push_back(Real("goal.radius_m", "m", Positive(100), 12 * kIn, "(12 in)", "arrival radius",
                   PE_FIELD(c.goal.value().radius_m)));

  v.push_back(Real("timing.tick_hz", "Hz", Positive(1000), 20, "",
                   "frame rate (from the scenario); frames whose utime is not their tick at this "
                   "rate are refused",
                   PE_FIELD(c.timing.tick_hz)));
  v.push_back(Real("timing.sensing_hz", "Hz", Positive(1000), 20, "",
                   "sensing task rate on sensor time", PE_FIELD(c.timing.sensing_hz)));
  v.push_back(Real("timing.mapping_hz", "Hz", Positive(1000), 20, "",
                   "mapping task rate on sensor time", PE_FIELD(c.timing.mapping_hz)));
  v.push_back(Real("timing.behaviour_hz", "Hz", Positive(1000), 20, "",
                   "behaviour task rate on sensor time", PE_FIELD(c.timing.behaviour_hz)));
  v.push_back(Real("timing.planner_hz", "Hz", Positive(1000), 20, "",
                   "planner task rate on sensor time", PE_FIELD(c.timing.planner_hz)));
  v.push_back(Real("timing.motor_hz", "Hz", Positive(1000), 20, "",
                   "motor control task rate on sensor time", PE_FIELD(c.timing.motor_hz)));
  v.push_back(Real("timing.telemetry_hz", "Hz", Positive(1000), 5, "", "telemetry rate",
                   PE_FIELD(c.timing.telemetry_hz)));
  v.push_back(Real("timing.belief_hz", "Hz", Positive(1000), 1, "", "belief snapshot rate",
                   PE_FIELD(c.timing.belief_hz)));

  Setting seed;
  seed.key = "seed";
  seed.type = SettingType::kSeed;
  seed.default_value = std::uint64_t{1};
  seed.meaning = "agent seed (the launcher derives it)";
  seed.get = [](const AgentConfig& c) { return SettingValue(c.seed); };
  seed.set = [](AgentConfig& c, const SettingValue& x) { c.seed = std::get<std::uint64_t>(x); };
  v.push_back(seed);

  for (const planner::PlannerField& f : planner::PlannerFields()) {
    v.push_back(PlannerLibrarySetting(f));
  }
  v.push_back(Integer("planner.cycles_per_tick", "cycles", Closed(0, 1000000), 25,
                      "cycles per planner run (budget cycles)",
                      PE_FIELD(c.planner.cycles_per_tick)));
  v.push_back(Real("planner.time_budget_ms", "ms", Closed(0, 1000), 5, "",
                   "wall time per planner run (budget time)", PE_FIELD(c.planner.time_budget_ms)));
  v.push_back(Choice("planner.budget", {"cycles", "time"}, 0,
                     "cycles: deterministic (lockstep); time: real-time runs only",
                     PE_FIELD(c.planner.budget)));
  v.push_back(Real("planner.flee_weight", "m per m of arc", Closed(0, 100), 2.0, "",
                   "flee: F gets -flee_weight x (apex arc at the first knots) (section 10)",
                   PE_FIELD(c.planner.flee_weight)));
  v.push_back(Real("planner.flee_horizon_m", "m", Positive(50), 120 * kIn, "(120 in)",
                   "the flee turn pays only as far as the path hides within this",
                   PE_FIELD(c.planner.flee_horizon_m)));
  v.push_back(Real("planner.unreachable_after_s", "s", Positive(600), 3, "",
                   "best path colliding this long: goal unreachable",
                   PE_FIELD(c.planner.unreachable_after_s)));

  v.push_back(Real("control.lookahead_m", "m", Positive(10), 12 * kIn, "(12 in)",
                   "pure-pursuit carrot distance", PE_FIELD(c.control.lookahead_m)));
  v.push_back(Real("control.stuck_window_s", "s", Positive(600), 3, "",
                   "stuck: moved less than stuck_distance_m in this window",
                   PE_FIELD(c.control.stuck_window_s)));
  v.push_back(Real("control.stuck_distance_m", "m", Closed(0, 100), 18 * kIn, "(18 in)",
                   "stuck: moved less than this in the window",
                   PE_FIELD(c.control.stuck_distance_m)));
  v.push_back(Real("control.random_walk_s", "s", Positive(600), 3, "",
                   "length of a random walk (all behaviours)", PE_FIELD(c.control.random_walk_s)));
  v.push_back(Real("control.circle_radius_m", "m", Closed(0.2, 100), 1.0, "",
                   "turn radius of `--policy circle`", PE_FIELD(c.control.circle_radius_m)));
  v.push_back(Real("control.turn_accel_rps2", "rad/s²", Positive(1e4), 40, "",
                   "path following: largest change of commanded turn rate per second (keeps a "
                   "switch of best path from jerking the robot)",
                   PE_FIELD(c.control.turn_accel_rps2)));
  v.push_back(Real("control.turn_radius_m", "m", Closed(0, 1), 0.12, "",
                   "path following: turning round (the carrot over 60 degrees off) goes on an "
                   "arc of this radius where the map leaves room for its sweep; 0 turns in place",
                   PE_FIELD(c.control.turn_radius_m)));
  v.push_back(Real("control.tight_turn_radius_m", "m", Closed(0, 1), 0.10, "",
                   "turning round: the arc tried where the turn_radius_m one has no room (a "
                   "narrower sweep; still a circle over the stall metric's 0.18 m); 0: none",
                   PE_FIELD(c.control.tight_turn_radius_m)));
  v.push_back(Flag("control.blocked_reflex", true,
                   "held in place while commanded to move: try escape motions",
                   PE_FIELD(c.control.blocked_reflex)));

  v.push_back(Flag("behaviour.prediction", true,
                   "pursuer: Algorithm 4 (false: pursue the last sighting)",
                   PE_FIELD(c.behaviour.prediction)));
  v.push_back(Flag("behaviour.smart_seeding", true,
                   "pursuer: seeds round the last sighting (false: explore)",
                   PE_FIELD(c.behaviour.smart_seeding)));
  v.push_back(Flag("behaviour.intercept", true,
                   "pursuer in sight: the intercept point on the predicted shape (false: the "
                   "paper's d_prediction ahead)",
                   PE_FIELD(c.behaviour.intercept)));
  v.push_back(Flag("behaviour.flee", true, "evader: flee mode (false: straight to evade when seen)",
                   PE_FIELD(c.behaviour.flee)));
  v.push_back(Flag("behaviour.evade", true,
                   "evader: evade mode (false: back to the goal once unseen)",
                   PE_FIELD(c.behaviour.evade)));
  v.push_back(Integer("behaviour.explore_seeds", "seeds", Closed(1, 4096), 256,
                      "Algorithm 3 seeds per choice (explore, evade)",
                      PE_FIELD(c.behaviour.explore_seeds)));
  v.push_back(Integer("behaviour.seed_rays", "rays", Closed(4, 3600), 180, "rays per seed",
                      PE_FIELD(c.behaviour.seed_rays)));
  v.push_back(Real("behaviour.seed_range_m", "m", Positive(100), 240 * kIn, "(240 in)",
                   "ray length cap (vision range)", PE_FIELD(c.behaviour.seed_range_m)));
  v.push_back(Integer("behaviour.smart_seeds", "seeds", Closed(1, 4096), 64,
                      "smart seeding: seeds per choice", PE_FIELD(c.behaviour.smart_seeds)));
  v.push_back(Real("behaviour.smart_radius_m", "m", Positive(10), 60 * kIn, "(60 in)",
                   "smart seeding: seeds within this of the last sighting",
                   PE_FIELD(c.behaviour.smart_radius_m)));
  v.push_back(Real("behaviour.track_window_s", "s", Positive(30), 2, "",
                   "prediction: track window Δt", PE_FIELD(c.behaviour.track_window_s)));
  v.push_back(Real("behaviour.prediction_min_time_s", "s", Positive(10), 1, "",
                   "d_prediction_min = perceived speed x this",
                   PE_FIELD(c.behaviour.prediction_min_time_s)));
  v.push_back(Real("behaviour.rechoose_hz", "Hz", Positive(20), 2, "",
                   "at most this many seed choices per second", PE_FIELD(c.behaviour.rechoose_hz)));
  v.push_back(Real("behaviour.sight_lost_s", "s", Closed(0, 5), 0.25, "",
                   "out of sight this long: sight is lost", PE_FIELD(c.behaviour.sight_lost_s)));
  v.push_back(Real("behaviour.smart_seeding_timeout_s", "s", Positive(120), 10, "",
                   "smart seeding gives up after this",
                   PE_FIELD(c.behaviour.smart_seeding_timeout_s)));
  v.push_back(Real("behaviour.resume_after_s", "s", Positive(120), 5, "",
                   "evader: unseen this long: back to the goal",
                   PE_FIELD(c.behaviour.resume_after_s)));
  v.push_back(Real("behaviour.evade_radius_m", "m", Closed(0, 100), 0, "",
                   "evader: hiding points within this (0 = anywhere)",
                   PE_FIELD(c.behaviour.evade_radius_m)));
  v.push_back(Real("behaviour.unknown_weight", "", Closed(0, 10), 0.5, "",
                   "pursuer explore: weight of the unknown area near a seed",
                   PE_FIELD(c.behaviour.unknown_weight)));
  v.push_back(Real("behaviour.explore_min_hop_m", "m", Closed(0, 100), 1.5, "",
                   "pursuer explore: a new seed lies at least this far off",
                   PE_FIELD(c.behaviour.explore_min_hop_m)));
  v.push_back(Real("behaviour.score_change", "", Positive(1), 0.1, "",
                   "both: relative score change of the kept seed (explore, hiding point) that "
                   "re-chooses it",
                   PE_FIELD(c.behaviour.score_change)));
  v.push_back(Real("behaviour.keep_margin", "", Closed(0, 1), 0.05, "",
                   "both: a seed re-chosen on a score change must beat the kept one by this share",
                   PE_FIELD(c.behaviour.keep_margin)));
  v.push_back(Choice("behaviour.pursuer_kind", {"paper", "naive"}, 0,
                     "paper pursuer or the naive baseline", PE_FIELD(c.behaviour.pursuer_kind)));
  v.push_back(Choice("behaviour.evader_intent", {"goal", "survive"}, 0,
                     "go to the goal, or only last the time limit (the launcher sets it from the "
                     "scenario's intent)",
                     PE_FIELD(c.behaviour.evader_intent)));
  v.push_back(Choice("behaviour.evader_kind", {"paper", "direct"}, 0,
                     "paper evader or the direct baseline", PE_FIELD(c.behaviour.evader_kind)));

  v.push_back(Real("watchdog.frame_timeout_s", "s", Positive(600), 0.5, "",
                   "no frames this long: command zero", PE_FIELD(c.watchdog.frame_timeout_s)));
  v.push_back(Real("watchdog.exit_after_silence_s", "s", Positive(86400), 10, "",
                   "no frames this long after the first: exit",
                   PE_FIELD(c.watchdog.exit_after_silence_s)));
  v.push_back(Real("watchdog.startup_timeout_s", "s", Positive(86400), 60, "",
                   "no first frame this long: exit", PE_FIELD(c.watchdog.startup_timeout_s)));
  v.push_back(Flag("watchdog.stop_on_silence", true,
                   "command zero after `frame_timeout_s` without frames. The stop answers the last "
                   "tick, so in lockstep it could be taken for that tick's lost answer and change "
                   "the episode (seen once under ASan and heavy load, "
                   "`LossyBus.NetworkNamespacesCleanAndLossyLinksGiveTheSameEpisode`)",
                   PE_FIELD(c.watchdog.stop_on_silence),
                   "(pe_run and the tools: false in lockstep)"));
  return v;
}

#undef PE_FIELD

// Numbers as the docs write them: large powers of ten as 1e4, π by name, else 6 digits.
std::string FormatNumber(double v) {
  if (v == kPi) return "π";
  const double a = std::fabs(v);
  if (a >= 1e4) {
    const double e = std::round(std::log10(a));
    if (std::pow(10.0, e) == a) {
      return std::string(v < 0 ? "-" : "") + "1e" + std::to_string(static_cast<int>(e));
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Join(const std::vector<std::string>& words, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? sep : "") + words[i];
  return out;
}

std::string RangeCell(const Setting& s) {
  switch (s.type) {
    case SettingType::kReal:
    case SettingType::kInteger:
      return s.range.Text() + (s.range_note.empty() ? "" : ", " + s.range_note);
    case SettingType::kFlag:
      return "—";
    case SettingType::kChoice:
      return Join(s.choices, " \\| ");
    case SettingType::kText:
      return "non-empty";
    case SettingType::kSeed:
      return "unsigned 64-bit";
  }
  return "";
}

std::string ValueText(const SettingValue& v) {
  if (const double* d = std::get_if<double>(&v)) return FormatNumber(*d);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const std::string* t = std::get_if<std::string>(&v)) return *t;
  return std::to_string(std::get<std::uint64_t>(v));
}

std::string DefaultCell(const Setting& s) {
  if (s.required) return s.default_note;
  const std::string value = ValueText(s.default_value);
  return s.default_note.empty() ? value : value + " " + s.default_note;
}

std::string Row(const Setting& s, const std::string& key) {
  return "| `" + key + "`" + (s.symbol.empty() ? "" : " " + s.symbol) + " | " +
         (s.unit.empty() ? "—" : s.unit) + " | " + RangeCell(s) + " | " + DefaultCell(s) + " | " +
         s.meaning + " |\n";
}

}  // namespace

bool SettingRange::Contains(double v) const {
  return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

std::string SettingRange::Text() const {
  return std::string(min_open ? "(" : "[") + FormatNumber(min) + ", " + FormatNumber(max) +
         (max_open ? ")" : "]");
}

std::string Setting::Section() const { return key.substr(0, key.find('.')); }

std::string Setting::Leaf() const { return key.substr(key.rfind('.') + 1); }

std::span<const Setting> AgentSettings() {
  static const std::vector<Setting> schema = MakeSchema();
  return schema;
}

const Setting* FindSetting(const std::string& key) {
  for (const Setting& s : AgentSettings()) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

std::string NearestSettingKey(const std::string& key) {
  std::set<std::string> keys;
  for (const Setting& s : AgentSettings()) keys.insert(s.key);
  return NearestWord(key, keys);
}

SettingPairs SettingValues(const AgentConfig& c, const std::vector<std::string>& keys) {
  SettingPairs out;
  for (const std::string& key : keys) {
    const Setting* s = FindSetting(key);
    if (!s) throw std::invalid_argument("no such agent setting: " + key);
    out.emplace_back(key, ValueText(s->get(c)));
  }
  return out;
}

std::string SettingValuesLine(const SettingPairs& pairs) {
  std::string out;
  for (const auto& [key, value] : pairs) out += (out.empty() ? "" : " ") + key + "=" + value;
  return out;
}

std::string AgentSettingsTable() {
  std::string out =
      "| section.key | unit | range | default | meaning |\n| --- | --- | --- | --- | --- |\n";
  bool planner_row = false;
  for (const Setting& s : AgentSettings()) {
    if (!s.planner_library) {
      out += Row(s, s.key);
    } else if (!planner_row) {
      planner_row = true;
      out +=
          "| `planner.<setting>` | — | section 11.7 | section 11.7 | every planner library "
          "setting (population, C_w, A_w, P_w, flee knots, operator rates, niches, switching, "
          "reversing, the margin) under its own name |\n";
    }
  }
  return out;
}

std::string PlannerSettingsTable() {
  std::string out =
      "| setting | unit | range | default | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const Setting& s : AgentSettings()) {
    if (s.planner_library) out += Row(s, s.Leaf());
  }
  return out;
}

}  // namespace pe::agent
