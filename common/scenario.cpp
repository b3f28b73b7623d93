#include "common/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "common/input_error.hpp"
#include "common/yaml_fields.hpp"

#include <yaml-cpp/yaml.h>

namespace pe {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::array<double, 3> ReadTriple(const YamlView& v, const std::string& key, double min, double max,
                                 const std::array<double, 3>& fallback) {
  if (!v.Has(key)) return fallback;
  const YAML::Node n = v.Raw(key);
  if (!n.IsSequence() || n.size() != 3) v.Fail(key, "expected a list of three numbers");
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    double d = 0.0;
    try {
      d = n[i].as<double>();
    } catch (const YAML::Exception&) {
      v.Fail(key, "expected numbers, got '" + n[i].Scalar() + "'");
    }
    if (!std::isfinite(d) || d < min || d > max) {
      std::ostringstream m;
      m << "value " << d << " is outside [" << min << ", " << max << "]";
      v.Fail(key, m.str());
    }
    out[i] = d;
  }
  return out;
}

std::uint64_t ReadSeed(const YamlView& v) {
  if (!v.Has("seed")) return 1;
  const YAML::Node n = v.Raw("seed");
  long long s = 0;
  try {
    if (!n.IsScalar()) v.Fail("seed", "expected an integer");
    s = n.as<long long>();
  } catch (const YAML::Exception&) {
    v.Fail("seed", "expected an integer, got '" + n.Scalar() + "'");
  }
  if (s < 0) v.Fail("seed", "must not be negative");
  return static_cast<std::uint64_t>(s);
}

RobotSpec ReadRobot(const YamlView& r, std::set<std::string>& ids) {
  RobotSpec spec;
  if (!r.IsMap()) r.Fail("", "expected a mapping");
  spec.id = r.String("id");
  const bool id_ok = !spec.id.empty() && spec.id.size() <= 16 &&
                     std::all_of(spec.id.begin(), spec.id.end(), [](char c) {
                       return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
                     });
  if (!id_ok) {
    r.Fail("id", "'" + spec.id + "' must be 1..16 upper-case letters or digits");
  }
  if (!ids.insert(spec.id).second) r.Fail("id", "duplicate robot id '" + spec.id + "'");
  const std::string role = r.String("role");
  if (role == "pursuer") {
    spec.role = Role::kPursuer;
  } else if (role == "evader") {
    spec.role = Role::kEvader;
  } else {
    r.Fail("role", "unknown role '" + role + "' (expected pursuer or evader)");
  }
  const YamlView start = r.Child("start");
  constexpr double kBig = 1e6;
  spec.start.x = start.Double("x_m", -kBig, kBig);
  spec.start.y = start.Double("y_m", -kBig, kBig);
  spec.start.theta = WrapAngle(DegToRad(start.Double("theta_deg", -360.0, 360.0, 0.0)));
  spec.shape.length_m = r.Double("length_m", 0.01, 10.0, 18.0 * kMetresPerInch);
  spec.shape.base_m = r.Double("base_m", 0.01, 10.0, 12.0 * kMetresPerInch);
  spec.max_wheel_speed_mps = r.Double("max_wheel_speed_mps", 0.001, 100.0, 30.0 * kMetresPerInch);
  return spec;
}

// The radius of the largest disc inside the triangle: a necessary clearance, since every pose of
// the robot holds that disc, so a way too narrow for it is closed to the robot.
double InscribedRadiusM(const TriangleShape& shape) {
  const double side = std::hypot(shape.length_m, 0.5 * shape.base_m);
  return shape.base_m * shape.length_m / (shape.base_m + 2.0 * side);
}

// Whether a robot of this shape could get from `from` to within `radius_m` of `goal`: a flood
// fill over cells whose centre clearance could hold the inscribed disc somewhere in the cell.
// Necessary, not sufficient, so it refuses only goals that are walled off for this robot.
bool GoalMayBeReachable(const OccupancyGrid& grid, const TriangleShape& shape, const Vec2& from,
                        const Vec2& goal, double radius_m) {
  const int w = grid.width();
  const int h = grid.height();
  // A cell's centre lies (d - 1/2) cells from the nearest obstacle's edge, d the distance between
  // cell centres, and the disc's centre may be anywhere in the cell (up to half a diagonal from
  // its centre): a free cell is closed when an obstacle cell lies closer than need_cells.
  const double need_cells = InscribedRadiusM(shape) / grid.resolution_m() + 0.5 - M_SQRT1_2;
  // Closed cells: obstacles, and every cell within need_cells of an obstacle cell that borders free
  // space (the nearest obstacle cell of a free cell always does). Stamping a disc round each
  // boundary cell is far cheaper than a distance transform of the whole map.
  std::vector<std::uint8_t> closed(static_cast<std::size_t>(w) * h, 0);
  std::vector<std::pair<int, int>> disc;
  const int reach = static_cast<int>(std::ceil(need_cells));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy < need_cells * need_cells) disc.emplace_back(dx, dy);
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!grid.IsOccupied(x, y)) continue;
      closed[grid.Index(x, y)] = 1;
      bool borders_free = false;
      for (int ny = y - 1; ny <= y + 1 && !borders_free; ++ny) {
        for (int nx = x - 1; nx <= x + 1; ++nx) {
          if (grid.InBounds(nx, ny) && !grid.IsOccupied(nx, ny)) {
            borders_free = true;
            break;
          }
        }
      }
      if (!borders_free) continue;
      for (const auto& [dx, dy] : disc) {
        if (grid.InBounds(x + dx, y + dy)) closed[grid.Index(x + dx, y + dy)] = 1;
      }
    }
  }
  const CellIndex start = grid.WorldToCell(from);
  if (!grid.InBounds(start.x, start.y) || closed[grid.Index(start.x, start.y)]) {
    return true;  // the start check speaks for a blocked start
  }
  const double reach_m = radius_m + grid.resolution_m();
  bool arrived = false;
  FloodFill4(
      grid, start, [&](int x, int y) { return !closed[grid.Index(x, y)]; },
      [&](int x, int y) { return arrived = (grid.CellCenter(x, y) - goal).norm() <= reach_m; });
  return arrived;
}

}  // namespace

const char* RoleName(Role role) { return role == Role::kPursuer ? "pursuer" : "evader"; }

const char* IntentName(EvaderIntent intent) {
  return intent == EvaderIntent::kGoal ? "goal" : "survive";
}

int Scenario::pursuer_index() const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].role == Role::kPursuer) return static_cast<int>(i);
  }
  return -1;
}

int Scenario::first_evader_index() const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].role == Role::kEvader) return static_cast<int>(i);
  }
  return -1;
}

Scenario LoadScenario(const std::string& path) {
  const YamlView y = YamlView::LoadFile(path);
  Scenario s;
  s.path = path;
  s.text = ReadText(path);
  const std::string map = y.String("map");
  if (map.empty()) y.Fail("map", "must name a map YAML file");
  std::filesystem::path map_path(map);
  if (map_path.is_relative()) map_path = std::filesystem::path(path).parent_path() / map_path;
  s.map_path = map_path.lexically_normal().string();
  s.seed = ReadSeed(y);
  s.tick_hz = y.Double("tick_hz", 1.0, 1000.0, 20.0);
  s.physics_substeps = y.Int("physics_substeps", 1, 100, 4);
  s.time_limit_s = y.Double("time_limit_s", 0.1, 86400.0, 120.0);
  const std::string intent = y.String("intent", "goal");
  if (intent == "survive") {
    s.intent = EvaderIntent::kSurvive;
  } else if (intent != "goal") {
    y.Fail("intent", "expected 'goal' or 'survive', got '" + intent + "'");
  }

  const YamlView goal = y.Child("goal");
  s.goal.position = Vec2(goal.Double("x_m", -1e6, 1e6), goal.Double("y_m", -1e6, 1e6));
  s.goal.radius_m = goal.Double("radius_m", 0.001, 100.0, 12.0 * kMetresPerInch);

  if (y.Has("sensors")) {
    const YamlView sv = y.Child("sensors");
    if (!sv.IsMap()) y.Fail("sensors", "expected a mapping");
    const std::array<double, 3> deg =
        ReadTriple(sv, "range_angles_deg", -180.0, 180.0, {0.0, 45.0, -45.0});
    for (int i = 0; i < 3; ++i) s.sensors.range_angles_rad[i] = DegToRad(deg[i]);
    s.sensors.range_max_m = ReadTriple(sv, "range_max_m", 1e-6, 100.0, s.sensors.range_max_m);
    s.sensors.vision_fov_rad = DegToRad(sv.Double("vision_fov_deg", 1.0, 360.0, 360.0));
    s.sensors.vision_rays = sv.Int("vision_rays", 1, 4096, 180);
    s.sensors.vision_range_m = sv.Double("vision_range_m", 0.01, 1000.0, 240.0 * kMetresPerInch);
  }

  const YamlView robots = y.Child("robots");
  if (!robots.IsSequence() || robots.Size() == 0) y.Fail("robots", "expected a non-empty list");
  std::set<std::string> ids;
  int pursuers = 0;
  int evaders = 0;
  for (std::size_t i = 0; i < robots.Size(); ++i) {
    s.robots.push_back(ReadRobot(robots.Element(i), ids));
    (s.robots.back().role == Role::kPursuer ? pursuers : evaders)++;
  }
  if (pursuers != 1) {
    y.Fail("robots", "expected exactly one pursuer, found " + std::to_string(pursuers));
  }
  if (evaders < 1) y.Fail("robots", "expected at least one evader, found none");
  y.RejectUnknownKeys();
  return s;
}

std::string ScenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  out << YAML::Key << "map" << YAML::Value
      << std::filesystem::absolute(s.map_path).lexically_normal().string();
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  out << YAML::Key << "tick_hz" << YAML::Value << s.tick_hz;
  out << YAML::Key << "physics_substeps" << YAML::Value << s.physics_substeps;
  out << YAML::Key << "time_limit_s" << YAML::Value << s.time_limit_s;
  out << YAML::Key << "intent" << YAML::Value << IntentName(s.intent);
  out << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "x_m" << YAML::Value << s.goal.position.x();
  out << YAML::Key << "y_m" << YAML::Value << s.goal.position.y();
  out << YAML::Key << "radius_m" << YAML::Value << s.goal.radius_m;
  out << YAML::EndMap;
  const SensorSpec& n = s.sensors;
  out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "range_angles_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double a : n.range_angles_rad) out << RadToDeg(a);
  out << YAML::EndSeq;
  out << YAML::Key << "range_max_m" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double r : n.range_max_m) out << r;
  out << YAML::EndSeq;
  out << YAML::Key << "vision_fov_deg" << YAML::Value << RadToDeg(n.vision_fov_rad);
  out << YAML::Key << "vision_rays" << YAML::Value << n.vision_rays;
  out << YAML::Key << "vision_range_m" << YAML::Value << n.vision_range_m;
  out << YAML::EndMap;
  out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const RobotSpec& r : s.robots) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << r.id;
    out << YAML::Key << "role" << YAML::Value << RoleName(r.role);
    out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "x_m" << YAML::Value << r.start.x;
    out << YAML::Key << "y_m" << YAML::Value << r.start.y;
    out << YAML::Key << "theta_deg" << YAML::Value << RadToDeg(r.start.theta);
    out << YAML::EndMap;
    out << YAML::Key << "length_m" << YAML::Value << r.shape.length_m;
    out << YAML::Key << "base_m" << YAML::Value << r.shape.base_m;
    out << YAML::Key << "max_wheel_speed_mps" << YAML::Value << r.max_wheel_speed_mps;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void CheckScenarioOnMap(const Scenario& s, const OccupancyGrid& grid) {
  const auto where = [&](std::size_t i, const std::string& field) {
    std::ostringstream w;
    w << s.path << ": robots[" << i << "]." << field << ": ";
    return w.str();
  };
  if (!grid.ContainsWorld(s.goal.position)) {
    std::ostringstream m;
    m << s.path << ": goal: (" << s.goal.position.x() << ", " << s.goal.position.y()
      << ") is outside the map (" << grid.width_m() << " x " << grid.height_m() << " m)";
    throw InputError(m.str());
  }
  std::vector<Triangle> footprints;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    if (!grid.ContainsWorld(r.start.position())) {
      std::ostringstream m;
      m << where(i, "start") << "(" << r.start.x << ", " << r.start.y << ") is outside the map";
      throw InputError(m.str());
    }
    const Triangle tri = TriangleVertices(r.start, r.shape);
    if (TriangleHitsOccupied(grid, tri)) {
      // Name the first obstacle cell the footprint touches.
      Vec2 at = r.start.position();
      const double res = grid.resolution_m();
      const double reach = r.shape.circumradius_m();
      const CellIndex c0 = grid.WorldToCell(at - Vec2(reach, reach));
      const CellIndex c1 = grid.WorldToCell(at + Vec2(reach, reach));
      bool found = false;
      for (int iy = c0.y; iy <= c1.y && !found; ++iy) {
        for (int ix = c0.x; ix <= c1.x && !found; ++ix) {
          if (!grid.IsOccupied(ix, iy)) continue;
          const Vec2 lo(grid.origin().x() + ix * res, grid.origin().y() + iy * res);
          if (TriangleIntersectsBox(tri, lo, lo + Vec2(res, res))) {
            at = grid.CellCenter(ix, iy);
            found = true;
          }
        }
      }
      std::ostringstream m;
      m.precision(3);
      m << std::fixed << where(i, "start") << "the robot's footprint overlaps an obstacle at ("
        << at.x() << ", " << at.y() << ")";
      throw InputError(m.str());
    }
    for (std::size_t j = 0; j < footprints.size(); ++j) {
      if (TrianglesIntersect(tri, footprints[j])) {
        throw InputError(where(i, "start") + "the robot's footprint overlaps robot " +
                         s.robots[j].id + "'s");
      }
    }
    footprints.push_back(tri);
  }
  std::ostringstream goal;
  goal.precision(3);
  goal << std::fixed << s.path << ": goal: (" << s.goal.position.x() << ", " << s.goal.position.y()
       << ")";
  const CellIndex g = grid.WorldToCell(s.goal.position);
  if (grid.IsOccupied(g.x, g.y)) throw InputError(goal.str() + " is inside an obstacle");
  if (s.intent != EvaderIntent::kGoal) return;
  for (const RobotSpec& r : s.robots) {
    if (r.role != Role::kEvader) continue;
    if (!GoalMayBeReachable(grid, r.shape, r.start.position(), s.goal.position, s.goal.radius_m)) {
      throw InputError(goal.str() + " cannot be reached by " + r.id +
                       " from its start: every way there is narrower than its footprint");
    }
  }
}

}  // namespace pe
