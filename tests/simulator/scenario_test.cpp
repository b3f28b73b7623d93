// Scenario loading (good and bad files), and every map and scenario shipped in maps/.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tests/support/process.hpp"
#include "tools/pe_mapgen/mapgen.hpp"

namespace pe {
namespace {

const std::string kGood = R"(map: MAP
seed: 5
tick_hz: 25
physics_substeps: 2
time_limit_s: 60
goal: {x_m: 1.0, y_m: 14.0, radius_m: 0.25}
sensors:
  range_angles_deg: [0, 30, -30]
  range_max_m: [0.3, 0.4, 0.4]
  vision_fov_deg: 180
  vision_rays: 90
  vision_range_m: 5.0
robots:
  - id: P1
    role: pursuer
    start: {x_m: 1.0, y_m: 1.0, theta_deg: 90}
    max_wheel_speed_mps: 0.9144
  - id: E1
    role: evader
    start: {x_m: 14.24, y_m: 1.0}
)";

std::string WriteScenario(const std::string& text) {
  const std::string dir = test::TempDir();
  std::string t = text;
  const auto at = t.find("MAP");
  if (at != std::string::npos) t.replace(at, 3, test::SourcePath("maps/arena.yaml"));
  const std::string path = dir + "/s.yaml";
  std::ofstream(path) << t;
  return path;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error message of loading (and checking against its map) a scenario text.
std::string ErrorOf(const std::string& text) {
  try {
    const Scenario s = LoadScenario(WriteScenario(text));
    CheckScenarioOnMap(s, LoadMap(s.map_path).grid);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scenario, LoadsEveryField) {
  const std::string path = WriteScenario(kGood);
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.seed, 5u);
  EXPECT_DOUBLE_EQ(s.tick_hz, 25.0);
  EXPECT_EQ(s.physics_substeps, 2);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 60.0);
  EXPECT_DOUBLE_EQ(s.goal.position.y(), 14.0);
  EXPECT_DOUBLE_EQ(s.goal.radius_m, 0.25);
  EXPECT_NEAR(s.sensors.range_angles_rad[1], DegToRad(30), 1e-12);
  EXPECT_DOUBLE_EQ(s.sensors.range_max_m[2], 0.4);
  EXPECT_NEAR(s.sensors.vision_fov_rad, kPi, 1e-12);
  EXPECT_EQ(s.sensors.vision_rays, 90);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].id, "P1");
  EXPECT_EQ(s.robots[0].role, Role::kPursuer);
  EXPECT_NEAR(s.robots[0].start.theta, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.robots[0].max_wheel_speed_mps, 0.9144);
  EXPECT_EQ(s.robots[1].role, Role::kEvader);
  EXPECT_DOUBLE_EQ(s.robots[1].shape.length_m, 0.4572);  // defaults
  EXPECT_DOUBLE_EQ(s.robots[1].max_wheel_speed_mps, 0.762);
  EXPECT_EQ(s.map_path, test::SourcePath("maps/arena.yaml"));
  EXPECT_NE(s.text.find("vision_rays: 90"), std::string::npos);
  EXPECT_EQ(s.pursuer_index(), 0);
  EXPECT_EQ(s.first_evader_index(), 1);
  EXPECT_EQ(ErrorOf(kGood), "(no error)");
}

TEST(Scenario, IntentDefaultsToGoalAndSurviveIsRead) {
  EXPECT_EQ(LoadScenario(WriteScenario(kGood)).intent, EvaderIntent::kGoal);
  const Scenario s =
      LoadScenario(WriteScenario(Replace(kGood, "time_limit_s: 60\n", "intent: survive\n")));
  EXPECT_EQ(s.intent, EvaderIntent::kSurvive);
  EXPECT_NE(ErrorOf(Replace(kGood, "time_limit_s: 60\n", "intent: hide\n"))
                .find("s.yaml: intent: expected 'goal' or 'survive', got 'hide'"),
            std::string::npos);
}

TEST(Scenario, SavedTextLoadsBackToTheSameSettings) {
  const Scenario a =
      LoadScenario(WriteScenario(Replace(kGood, "time_limit_s: 60\n", "intent: survive\n")));
  const std::string path = test::TempDir() + "/saved.yaml";
  std::ofstream(path) << ScenarioToYaml(a);
  const Scenario b = LoadScenario(path);
  EXPECT_EQ(ScenarioToYaml(b), ScenarioToYaml(a));
  EXPECT_EQ(b.intent, EvaderIntent::kSurvive);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.goal.position, a.goal.position);
  EXPECT_EQ(b.robots[0].max_wheel_speed_mps, a.robots[0].max_wheel_speed_mps);
  EXPECT_NEAR(b.robots[0].start.theta, a.robots[0].start.theta, 1e-12);
  EXPECT_EQ(b.sensors.vision_rays, a.sensors.vision_rays);
  EXPECT_EQ(std::filesystem::path(b.map_path), std::filesystem::absolute(a.map_path));
}

TEST(Scenario, MissingOrWrongTypedFieldsAreNamed) {
  EXPECT_NE(ErrorOf(Replace(kGood, "goal: {x_m: 1.0, y_m: 14.0, radius_m: 0.25}\n", ""))
                .find("s.yaml: goal: missing required field"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "tick_hz: 25", "tick_hz: fast"))
                .find("s.yaml: tick_hz: expected a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "tick_hz: 25", "tick_hz: 5000"))
                .find("s.yaml: tick_hz: value 5000 is outside [1, 1000]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "start: {x_m: 14.24, y_m: 1.0}", "start: {y_m: 1.0}"))
                .find("s.yaml: robots[1].start.x_m: missing required field"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "  range_max_m: [0.3, 0.4, 0.4]", "  range_max_m: [0.3]"))
                .find("s.yaml: sensors.range_max_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "map: MAP\n", "")).find("s.yaml: map: missing"),
            std::string::npos);
}

TEST(Scenario, UnknownRoleDuplicateIdsAndPursuerCount) {
  EXPECT_NE(ErrorOf(Replace(kGood, "role: evader", "role: referee"))
                .find("s.yaml: robots[1].role: unknown role 'referee'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "id: E1", "id: P1")).find("robots[1].id: duplicate"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "id: E1", "id: e1")).find("robots[1].id"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "role: evader", "role: pursuer"))
                .find("s.yaml: robots: expected exactly one pursuer, found 2"),
            std::string::npos);
}

// The centre of the first obstacle cell of the arena away from its border walls (zero if none).
Vec2 ArenaObstacleCell() {
  const MapData map = LoadMap(test::SourcePath("maps/arena.yaml"));
  for (int y = 100; y < map.grid.height() - 100; ++y) {
    for (int x = 100; x < map.grid.width() - 100; ++x) {
      if (map.grid.At(x, y) == Cell::kOccupied) return map.grid.CellCenter(x, y);
    }
  }
  return Vec2::Zero();
}

TEST(Scenario, StartInsideAnObstacleIsNamed) {
  // Start the evader on an obstacle cell of the arena.
  const Vec2 at = ArenaObstacleCell();
  ASSERT_GT(at.x(), 0.0);
  const std::string e = ErrorOf(
      Replace(kGood, "start: {x_m: 14.24, y_m: 1.0}",
              "start: {x_m: " + std::to_string(at.x()) + ", y_m: " + std::to_string(at.y()) + "}"));
  EXPECT_NE(e.find("s.yaml: robots[1].start: the robot's footprint overlaps an obstacle at ("),
            std::string::npos)
      << e;
  EXPECT_NE(ErrorOf(Replace(kGood, "start: {x_m: 14.24, y_m: 1.0}", "start: {x_m: 20, y_m: 1}"))
                .find("robots[1].start: (20, 1) is outside the map"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(Replace(kGood, "x_m: 1.0, y_m: 14.0", "x_m: -1.0, y_m: 14.0")).find("s.yaml: goal:"),
      std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kGood, "start: {x_m: 14.24, y_m: 1.0}", "start: {x_m: 1.1, y_m: 1.1}"))
                .find("robots[1].start: the robot's footprint overlaps robot P1's"),
            std::string::npos);
}

TEST(Scenario, GoalInsideAnObstacleIsRefusedWithItsPosition) {
  const Vec2 at = ArenaObstacleCell();
  ASSERT_GT(at.x(), 0.0);
  char goal[80];
  std::snprintf(goal, sizeof goal, "x_m: %.4f, y_m: %.4f", at.x(), at.y());
  const std::string e = ErrorOf(Replace(kGood, "x_m: 1.0, y_m: 14.0", goal));
  char expected[120];
  std::snprintf(expected, sizeof expected, "s.yaml: goal: (%.3f, %.3f) is inside an obstacle",
                at.x(), at.y());
  EXPECT_NE(e.find(expected), std::string::npos) << e;
}

// A goal walled off by a ring whose only gap is narrower than the evader: refused at load (the
// episode would run to its time limit). A gap the robot fits through is accepted.
TEST(Scenario, GoalTheEvadersFootprintCannotReachIsRefused) {
  const std::string dir = test::TempDir();
  const auto error_with_gap = [&](int gap_px) {
    cv::Mat picture(200, 200, CV_8UC3, cv::Scalar::all(255));  // 0.05 m per pixel: 10 x 10 m
    cv::rectangle(picture, cv::Rect(100, 20, 80, 80), cv::Scalar::all(0), 4);  // the ring
    cv::rectangle(picture, cv::Rect(95, 60 - gap_px / 2, 10, gap_px), cv::Scalar::all(255),
                  cv::FILLED);  // its gap, in the left wall
    const std::string stem = dir + "/ring" + std::to_string(gap_px);
    EXPECT_TRUE(cv::imwrite(stem + ".png", picture));
    std::ofstream(stem + ".yaml") << "image: " << stem << ".png\nresolution: 0.05\n"
                                  << "origin: [0.0, 0.0, 0.0]\n";
    std::string text = Replace(kGood, "MAP", stem + ".yaml");
    text = Replace(text, "x_m: 1.0, y_m: 14.0", "x_m: 7.0, y_m: 7.0");  // inside the ring
    text = Replace(text, "start: {x_m: 14.24, y_m: 1.0}", "start: {x_m: 3.0, y_m: 3.0}");
    std::ofstream(dir + "/s.yaml") << text;
    try {
      const Scenario s = LoadScenario(dir + "/s.yaml");
      CheckScenarioOnMap(s, LoadMap(s.map_path).grid);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // 10 cm: the robot (18 x 12 in) holds a disc 22 cm across whatever its heading.
  const std::string narrow = error_with_gap(2);
  EXPECT_NE(narrow.find("goal: (7.000, 7.000) cannot be reached by E1 from its start"),
            std::string::npos)
      << narrow;
  EXPECT_EQ(error_with_gap(16), "(no error)");  // 80 cm
}

TEST(ShippedFiles, EveryMapAndScenarioLoads) {
  int maps = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::SourcePath("maps"))) {
    if (e.path().extension() != ".yaml") continue;
    const MapData m = LoadMap(e.path().string());
    EXPECT_EQ(m.grid.width(), 600) << e.path();
    EXPECT_EQ(m.grid.height(), 600) << e.path();
    EXPECT_DOUBLE_EQ(m.grid.resolution_m(), kMetresPerInch) << e.path();
    ++maps;
  }
  EXPECT_GE(maps, 3);  // arena, arena2, open
  int scenarios = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::SourcePath("maps/scenarios"))) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = LoadScenario(e.path().string());
    const MapData m = LoadMap(s.map_path);
    EXPECT_NO_THROW(CheckScenarioOnMap(s, m.grid)) << e.path();
    ++scenarios;
  }
  EXPECT_GE(scenarios, 7);  // arena_*, arena2_* (three each), open
}

// The generator's layout with the starts and goal of a shipped scenario.
mapgen::Layout LayoutOf(const Scenario& s) {
  mapgen::Layout layout;
  layout.pursuer_start = s.robots[static_cast<std::size_t>(s.pursuer_index())].start;
  layout.evader_start = s.robots[static_cast<std::size_t>(s.first_evader_index())].start;
  layout.goal = s.goal.position;
  return layout;
}

TEST(ShippedFiles, ArenaHasHiddenStartsAndAReachableGoal) {
  const MapData m = LoadMap(test::SourcePath("maps/arena.yaml"));
  const mapgen::Layout layout =
      LayoutOf(LoadScenario(test::SourcePath("maps/scenarios/arena_0pct.yaml")));
  EXPECT_TRUE(mapgen::StartsHidden(m.picture_bgr, layout));
  EXPECT_TRUE(mapgen::GoalReachable(m.picture_bgr, layout));
  // A fact about the shipped arena (drawn before the centre check, and kept as it is): the
  // evader's shortest path goes up the right wall and along the top, 248.5 in from the centre at
  // its closest, so the map does not meet the paper's premise of a meeting in the centre.
  EXPECT_NEAR(mapgen::CentreApproachM(m.picture_bgr, layout) / kMetresPerInch, 248.5, 0.1);
  EXPECT_FALSE(mapgen::PassesCentre(m.picture_bgr, layout));
  // The speeds of the paper's three scenarios, the same on both arenas.
  for (const char* arena : {"arena", "arena2"}) {
    for (const auto& [pct, inches] :
         {std::pair{"0pct", 30.0}, std::pair{"10pct", 33.0}, std::pair{"20pct", 36.0}}) {
      const std::string file = std::string(arena) + "_" + pct + ".yaml";
      const Scenario sc = LoadScenario(test::SourcePath("maps/scenarios/" + file));
      EXPECT_NEAR(sc.robots[static_cast<std::size_t>(sc.pursuer_index())].max_wheel_speed_mps,
                  inches * kMetresPerInch, 1e-9)
          << file;
      EXPECT_NEAR(sc.robots[static_cast<std::size_t>(sc.first_evader_index())].max_wheel_speed_mps,
                  30.0 * kMetresPerInch, 1e-9)
          << file;
      EXPECT_EQ(sc.map_path, test::SourcePath("maps/" + std::string(arena) + ".yaml")) << file;
    }
  }
}

TEST(ShippedFiles, SecondArenaPassesEveryCheckAndIsTheGeneratorsDrawing) {
  const MapData m = LoadMap(test::SourcePath("maps/arena2.yaml"));
  const Scenario s = LoadScenario(test::SourcePath("maps/scenarios/arena2_0pct.yaml"));
  const mapgen::Layout layout = LayoutOf(s);
  EXPECT_TRUE(mapgen::StartsHidden(m.picture_bgr, layout));
  EXPECT_TRUE(mapgen::GoalReachable(m.picture_bgr, layout));
  EXPECT_TRUE(mapgen::PassesCentre(m.picture_bgr, layout));
  EXPECT_NEAR(mapgen::CentreApproachM(m.picture_bgr, layout) / kMetresPerInch, 22.5, 0.1);
  // maps/experiments/README.md's rule: the first seed from 2 upward that passes (seed 2 is the
  // first arena, which fails the centre check), as pe_mapgen --seed 2 draws it.
  const mapgen::Generated g = mapgen::Generate(mapgen::Kind::kArena, 2, mapgen::Layout{});
  EXPECT_EQ(g.seed_used, 3u);
  EXPECT_EQ(g.attempts, 2);
  // The drawing is floating point (polygon corners from sin/cos): the committed picture is the
  // release build's (g++), and clang's -O1 sanitizer build draws some edges a pixel apart.
#if defined(__clang__)
  GTEST_SKIP() << "pixel comparison only with the release compiler (g++) that drew maps/arena2.png";
#else
  EXPECT_EQ(cv::norm(g.picture_bgr, m.picture_bgr, cv::NORM_L1), 0.0);
#endif
}

TEST(MapGen, SameSeedSamePictureAndTheChecksHold) {
  const mapgen::Layout layout;
  const mapgen::Generated a = mapgen::Generate(mapgen::Kind::kArena, 11, layout);
  const mapgen::Generated b = mapgen::Generate(mapgen::Kind::kArena, 11, layout);
  EXPECT_EQ(cv::norm(a.picture_bgr, b.picture_bgr, cv::NORM_L1), 0.0);
  EXPECT_TRUE(mapgen::StartsHidden(a.picture_bgr, layout));
  EXPECT_TRUE(mapgen::GoalReachable(a.picture_bgr, layout));
  EXPECT_TRUE(mapgen::PassesCentre(a.picture_bgr, layout));
  // A wall across the whole map makes the goal unreachable.
  cv::Mat blocked = a.picture_bgr.clone();
  blocked.row(300).setTo(cv::Scalar(0, 0, 0));
  EXPECT_FALSE(mapgen::GoalReachable(blocked, layout));
}

// White picture of the layout's size with the generator's 2 px outer wall.
cv::Mat WalledPicture(const mapgen::Layout& layout) {
  cv::Mat pic(layout.size_px, layout.size_px, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(pic, cv::Rect(0, 0, layout.size_px, layout.size_px), cv::Scalar(0, 0, 0), 2);
  return pic;
}

TEST(MapGen, CentreCheckFailsWhenTheOnlyRouteHugsTheEdge) {
  const mapgen::Layout layout;
  cv::Mat pic = WalledPicture(layout);
  // A block over the middle leaves only a ring along the walls, 200 in or more from the centre.
  cv::rectangle(pic, cv::Rect(100, 100, 400, 400), cv::Scalar(0, 0, 0), cv::FILLED);
  ASSERT_TRUE(mapgen::GoalReachable(pic, layout));
  EXPECT_GT(mapgen::CentreApproachM(pic, layout), 200.0 * kMetresPerInch);
  EXPECT_FALSE(mapgen::PassesCentre(pic, layout));
}

TEST(MapGen, CentreCheckPassesThroughAGapAtTheCentre) {
  const mapgen::Layout layout;
  cv::Mat pic = WalledPicture(layout);
  // A wall from top to bottom between the evader and its goal, open only at rows 270..329.
  cv::rectangle(pic, cv::Rect(295, 0, 10, 270), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::rectangle(pic, cv::Rect(295, 330, 10, 270), cv::Scalar(0, 0, 0), cv::FILLED);
  ASSERT_TRUE(mapgen::GoalReachable(pic, layout));
  EXPECT_LT(mapgen::CentreApproachM(pic, layout), 30.0 * kMetresPerInch);
  EXPECT_TRUE(mapgen::PassesCentre(pic, layout));
}

TEST(MapGen, CentreApproachIsTheHandComputedDistance) {
  mapgen::Layout layout;
  const cv::Mat pic = WalledPicture(layout);
  // Start and goal in grid row 400 of an empty map: the shortest path is that row (any diagonal
  // step costs more). Its cells nearest the centre (300, 300) in have their centres at
  // (299.5, 400.5) and (300.5, 400.5) in, hypot(0.5, 100.5) in away.
  layout.evader_start = {500.5 * kMetresPerInch, 400.5 * kMetresPerInch, 0.0};
  layout.goal = {100.5 * kMetresPerInch, 400.5 * kMetresPerInch};
  EXPECT_NEAR(mapgen::CentreApproachM(pic, layout), std::hypot(0.5, 100.5) * kMetresPerInch, 1e-9);
  EXPECT_FALSE(mapgen::PassesCentre(pic, layout));
  layout.centre_radius_m = 101.0 * kMetresPerInch;
  EXPECT_TRUE(mapgen::PassesCentre(pic, layout));
  // No path at all: no approach.
  cv::Mat walled = pic.clone();
  walled.col(300).setTo(cv::Scalar(0, 0, 0));
  EXPECT_EQ(mapgen::CentreApproachM(walled, layout), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(mapgen::PassesCentre(walled, layout));
}

}  // namespace
}  // namespace pe
