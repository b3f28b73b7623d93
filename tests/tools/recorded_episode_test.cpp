// pe_log and pe_view on a real episode: pe_run records it with --log while a live pe_view listens
// on the same LCM URL; then the log is summarised, checked, altered, and rendered.

#include <gtest/gtest.h>
#include <signal.h>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "common/belief_code.hpp"
#include "tests/support/process.hpp"
#include "tools/pe_log/episode_log.hpp"
#include "tools/pe_log/logged_scenario.hpp"
#include "tools/pe_view/renderer.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

struct Recorded {
  std::string dir;
  std::string log_path;
  std::string live_png;
  std::string recorded_path;  // the same episode by pe_log record
  nlohmann::json live;        // pe_run's JSON line
  bool ok = false;            // the episode was recorded
  int live_view_exit = -1;
  std::string live_view_err;
};

class RecordedEpisode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rec_ = new Recorded;
    rec_->dir = TempDir();
    rec_->log_path = rec_->dir + "/episode.lcmlog";
    rec_->live_png = rec_->dir + "/live.png";
    const std::string url = UniqueLcmUrl();
    Process view(
        {BinPath("pe_view"), "--lcm-url", url, "--png", rec_->live_png, "--timeout-s", "300"});
    rec_->recorded_path = rec_->dir + "/recorded.lcmlog";
    Process recorder({BinPath("pe_log"), "record", rec_->recorded_path, "--lcm-url", url});
    std::this_thread::sleep_for(300ms);  // pe_view and the recorder subscribe before the start
    const RunResult r =
        pe::test::Run({BinPath("pe_run"), SourcePath("maps/scenarios/arena_0pct.yaml"), "--seed",
                       "5", "--log", rec_->log_path, "--lcm-url", url},
                      300s);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    rec_->live = nlohmann::json::parse(launch::LastLine(r.out));
    const std::optional<int> code = view.Wait(20s);
    rec_->live_view_exit = code ? *code : view.Stop();
    rec_->live_view_err = view.Stderr();
    std::this_thread::sleep_for(200ms);  // the last messages in flight
    recorder.Signal(SIGINT);
    ASSERT_EQ(recorder.Wait(10s), std::optional<int>(0)) << recorder.Stderr();
    rec_->ok = true;
  }
  void SetUp() override { ASSERT_TRUE(rec_->ok) << "the episode could not be recorded"; }
  static void TearDownTestSuite() {
    delete rec_;
    rec_ = nullptr;
  }
  static Recorded* rec_;
};
Recorded* RecordedEpisode::rec_ = nullptr;

cv::Vec3b Bgr(const cv::Scalar& s) {
  return cv::Vec3b(static_cast<std::uint8_t>(s[0]), static_cast<std::uint8_t>(s[1]),
                   static_cast<std::uint8_t>(s[2]));
}

// The robot's colour fills the 3x3 pixels around its logged centroid.
void ExpectRobotAt(const cv::Mat& img, const cv::Point2d& p, const cv::Scalar& colour,
                   const std::string& what) {
  const cv::Point c(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      EXPECT_EQ(img.at<cv::Vec3b>(c + cv::Point(dx, dy)), Bgr(colour)) << what << " at " << c;
    }
  }
}

// Checks both robots in an image rendered at time t_us from this log.
void ExpectRobotsAtLoggedPoses(const cv::Mat& img, const logs::EpisodeLog& log,
                               const view::Renderer& r, std::int64_t t_us) {
  const pe::world_state_t* truth = logs::LastAtOrBefore(log.truth(), t_us);
  ASSERT_NE(truth, nullptr);
  for (const pe::robot_state_t& robot : truth->robots) {
    const cv::Scalar colour = robot.role == "pursuer" ? view::kPursuerBgr : view::kEvaderBgr;
    ExpectRobotAt(img, r.WorldToPixel(Vec2(robot.x, robot.y)), colour, robot.robot_id);
  }
}

TEST_F(RecordedEpisode, SummaryEqualsTheLiveRunLine) {
  const RunResult r = pe::test::Run({BinPath("pe_log"), "summary", rec_->log_path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(launch::LastLine(r.out));
  for (const char* key : {"outcome", "sim_time_s", "evader_goal_distance_in",
                          "pursuer_evader_distance_in", "seed", "ticks", "reason"}) {
    EXPECT_EQ(j[key], rec_->live[key]) << key << ": log " << j << " live " << rec_->live;
  }
  // Every event of the file is counted, the sensor frames it does not decode included.
  std::int64_t events = 0, sensors = 0;
  lcm::LogFile file(rec_->log_path, "r");
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    ++events;
    sensors += ev->channel.rfind("SENSORS_", 0) == 0;
  }
  ASSERT_GT(sensors, 0);
  EXPECT_EQ(j["log"]["events"].get<std::int64_t>(), events) << j["log"];
  EXPECT_EQ(j["log"]["skipped"].get<std::int64_t>(), sensors) << j["log"];
  // Time per behaviour of both agents, summing to about the episode's length.
  ASSERT_TRUE(j["mode_time_s"].contains("P1") && j["mode_time_s"].contains("E1")) << j;
  for (const char* id : {"P1", "E1"}) {
    double total = 0.0;
    for (const auto& [mode, s] : j["mode_time_s"][id].items()) total += s.get<double>();
    EXPECT_NEAR(total, j["sim_time_s"].get<double>(), 0.5) << id << ": " << j["mode_time_s"][id];
  }
}

// pe_log telemetry: the agent's modes over time, each row beside the robot's logged pose.
TEST_F(RecordedEpisode, TelemetryTableListsModesBesideTheTruth) {
  const RunResult r =
      pe::test::Run({BinPath("pe_log"), "telemetry", rec_->recorded_path, "--robot", "P1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header, line;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,theta_rad,mode,goal_x_m,goal_y_m,path_feasible", 0), 0u);
  const logs::EpisodeLog log = logs::ReadEpisodeLog(rec_->recorded_path, false);
  int rows = 0;
  double last_t = -1.0;
  std::set<std::string> modes;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 5u) << line;
    const double t = std::stod(f[0]);
    EXPECT_GT(t, last_t) << line;
    last_t = t;
    modes.insert(f[4]);
    const pe::world_state_t* w =
        logs::LastAtOrBefore(log.truth(), static_cast<std::int64_t>(std::llround(t * 1e6)));
    ++rows;
    if (w == nullptr) {  // before the first TRUTH: the pose is left empty
      EXPECT_TRUE(f[1].empty()) << line;
      continue;
    }
    for (const pe::robot_state_t& robot : w->robots) {
      if (robot.robot_id == "P1") {
        EXPECT_NEAR(std::stod(f[1]), robot.x, 1e-4) << line;
      }
    }
  }
  EXPECT_GT(rows, 10);
  EXPECT_TRUE(modes.count("explore")) << "the pursuer explores first";
  const RunResult bad =
      pe::test::Run({BinPath("pe_log"), "telemetry", rec_->recorded_path, "--robot", "X9"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("X9"), std::string::npos) << bad.err;
}

TEST_F(RecordedEpisode, CheckMatchesALosslessRecordingTickForTick) {
  const RunResult r = pe::test::Run({BinPath("pe_log"), "check", rec_->recorded_path}, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("match: " + std::to_string(rec_->live["ticks"].get<long>()) + " ticks"), 0u)
      << r.out;
}

TEST_F(RecordedEpisode, CheckMatchesTheFreshLogTickForTick) {
  const RunResult r = pe::test::Run({BinPath("pe_log"), "check", rec_->log_path}, 60s);
  ASSERT_EQ(r.out.find("mismatch"), std::string::npos) << r.out;
  if (r.out.find("gap at tick") != std::string::npos) {
    // lcm-logger lost a whole tick on a loaded machine: every tick before it matched.
    GTEST_SKIP() << "the log has a gap, the audit could not finish: " << r.out;
  }
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("match: (\\d+) ticks"))) << r.out;
  const long compared = std::stol(m[1]);
  EXPECT_GT(compared, 0);
  EXPECT_LE(compared, rec_->live["ticks"].get<long>());
  // The logger may lose a TRUTH now and then; the re-simulation still covers every tick.
  EXPECT_GE(compared, rec_->live["ticks"].get<long>() * 9 / 10) << r.out;
}

TEST_F(RecordedEpisode, CheckFailsOnALogWithAlteredMotorCommands) {
  constexpr std::int64_t kAlteredFrom = 20;
  const std::string altered = rec_->dir + "/altered.lcmlog";
  std::int64_t altered_from = kAlteredFrom;
  {
    lcm::LogFile in(rec_->log_path, "r");
    lcm::LogFile out(altered, "w");
    ASSERT_TRUE(in.good() && out.good());
    int changed = 0;
    std::int64_t first_altered = -1;
    while (const lcm::LogEvent* ev = in.readNextEvent()) {
      lcm::LogEvent copy = *ev;
      std::vector<std::uint8_t> buf;
      pe::motor_command_t cmd;
      if (ev->channel == "MOTOR_E1" && cmd.decode(ev->data, 0, ev->datalen) == ev->datalen &&
          cmd.tick >= kAlteredFrom) {
        // Spin the other way than logged (a different command whatever it was).
        const bool spinning_left = cmd.left == -1.0 && cmd.right == 1.0;
        cmd.left = spinning_left ? 1.0 : -1.0;
        cmd.right = -cmd.left;
        buf.resize(static_cast<std::size_t>(cmd.getEncodedSize()));
        cmd.encode(buf.data(), 0, static_cast<int>(buf.size()));
        copy.data = buf.data();
        copy.datalen = static_cast<std::int32_t>(buf.size());
        ++changed;
        if (first_altered < 0 || cmd.tick < first_altered) first_altered = cmd.tick;
      }
      ASSERT_EQ(out.writeEvent(&copy), 0);
    }
    ASSERT_GT(changed, 0);
    altered_from = first_altered;  // kAlteredFrom unless the logger lost that tick
  }
  const RunResult r = pe::test::Run({BinPath("pe_log"), "check", altered}, 60s);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("mismatch at tick " + std::to_string(altered_from) + ":"), std::string::npos)
      << r.out;
}

// Without a display, --window is bad input (exit 2 and what to use instead), not an abort in Qt.
TEST_F(RecordedEpisode, WindowWithoutADisplayExitsTwoNamingTheAlternatives) {
  const RunResult r = pe::test::Run({"/usr/bin/env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY",
                                     BinPath("pe_view"), "--log", rec_->log_path, "--window"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--window needs a display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--png"), std::string::npos) << r.err;
}

TEST_F(RecordedEpisode, PngHasTheRobotsColoursAtTheirLoggedPoses) {
  const std::string png = rec_->dir + "/at3.png";
  const RunResult r =
      pe::test::Run({BinPath("pe_view"), "--log", rec_->log_path, "--png", png, "--at", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const logs::EpisodeLog log = logs::ReadEpisodeLog(rec_->log_path, false);
  const auto logged = logs::LoadLoggedScenario(*log.provenance());
  const view::Renderer renderer(logged->map, &logged->scenario, view::RenderOptions{});
  EXPECT_EQ(img.size(), renderer.layout().canvas);
  ExpectRobotsAtLoggedPoses(img, log, renderer, 3000000);
}

TEST_F(RecordedEpisode, BeliefPanesShowObstaclesWhereEachAgentSawThem) {
  const std::string png = rec_->dir + "/end.png";
  const RunResult r = pe::test::Run({BinPath("pe_view"), "--log", rec_->log_path, "--png", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const logs::EpisodeLog log = logs::ReadEpisodeLog(rec_->log_path, false);
  const auto logged = logs::LoadLoggedScenario(*log.provenance());
  const view::Renderer renderer(logged->map, &logged->scenario, view::RenderOptions{});
  const std::int64_t end = log.FinalEpisode()->utime;
  const auto belief = [&](const std::string& id) {
    const pe::belief_map_t* b = logs::LastAtOrBefore(log.beliefs().at(id), end);
    EXPECT_NE(b, nullptr) << id;
    std::optional<OccupancyGrid> g = DecodeBelief(*b);
    EXPECT_TRUE(g) << id;
    return g.value_or(OccupancyGrid());
  };
  const OccupancyGrid pursuer = belief("P1");
  const OccupancyGrid evader = belief("E1");
  const pe::world_state_t* truth = logs::LastAtOrBefore(log.truth(), end);
  // Cells that are `want` in `mine` and whose 3x3 block is unknown in the other's (a pane pixel
  // covers 2x2 cells), away from both robots (so that no drawn triangle or label covers them).
  const auto cells = [&](const OccupancyGrid& mine, const OccupancyGrid& other, Cell want) {
    std::vector<CellIndex> out;
    for (int iy = 1; iy + 1 < mine.height(); ++iy) {
      for (int ix = 1; ix + 1 < mine.width(); ++ix) {
        if (mine.At(ix, iy) != want) continue;
        bool ok = true;
        for (int dy = -1; dy <= 1 && ok; ++dy) {
          for (int dx = -1; dx <= 1 && ok; ++dx) ok = other.At(ix + dx, iy + dy) == Cell::kUnknown;
        }
        for (const pe::robot_state_t& rs : truth->robots) {
          ok = ok && (mine.CellCenter(ix, iy) - Vec2(rs.x, rs.y)).norm() > 1.5;
        }
        if (ok) out.push_back({ix, iy});
      }
    }
    return out;
  };
  const auto share_of = [&](const std::vector<CellIndex>& list, const OccupancyGrid& g,
                            const cv::Rect& pane, const cv::Vec3b& colour) {
    int hits = 0, checked = 0;
    int misses_shown = 0;
    for (const CellIndex& c : list) {
      const cv::Point2d p = renderer.ToPane(g.CellCenter(c), pane);
      // Not under the pane's frame or its caption ("Pursuer view" at the top left).
      const cv::Point2d local = p - cv::Point2d(pane.x, pane.y);
      if (local.x < 2 || local.y < 2 || local.x > pane.width - 3 || local.y > pane.height - 3 ||
          (local.x < 110 && local.y < 26)) {
        continue;
      }
      ++checked;
      const cv::Vec3b got = img.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
      hits += got == colour;
      if (got != colour && misses_shown++ < 5) {
        std::cerr << "cell (" << c.x << ", " << c.y << ") at pixel " << p << ": " << got << "\n";
      }
    }
    EXPECT_GT(checked, 10);
    return checked == 0 ? 0.0 : static_cast<double>(hits) / checked;
  };
  const cv::Vec3b black(0, 0, 0), grey(view::kUnknownGrey, view::kUnknownGrey, view::kUnknownGrey);
  const view::Layout& l = renderer.layout();
  // Obstacles only the pursuer saw: black in its pane, unknown grey in the evader's.
  const auto p_only = cells(pursuer, evader, Cell::kOccupied);
  ASSERT_GE(p_only.size(), 20u) << "the pursuer saw too few obstacles the evader did not";
  EXPECT_GE(share_of(p_only, pursuer, l.pursuer_pane, black), 0.9);
  EXPECT_GE(share_of(p_only, evader, l.evader_pane, grey), 0.9);
  const auto e_only = cells(evader, pursuer, Cell::kOccupied);
  ASSERT_GE(e_only.size(), 20u) << "the evader saw too few obstacles the pursuer did not";
  EXPECT_GE(share_of(e_only, evader, l.evader_pane, black), 0.9);
  EXPECT_GE(share_of(e_only, pursuer, l.pursuer_pane, grey), 0.9);
}

TEST_F(RecordedEpisode, LiveViewerWroteThePngOfTheEpisodesEnd) {
  EXPECT_EQ(rec_->live_view_exit, 0) << rec_->live_view_err;
  const cv::Mat img = cv::imread(rec_->live_png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << rec_->live_view_err;
  const logs::EpisodeLog log = logs::ReadEpisodeLog(rec_->log_path, false);
  const auto logged = logs::LoadLoggedScenario(*log.provenance());
  const view::Renderer renderer(logged->map, &logged->scenario, view::RenderOptions{});
  // The live viewer listens over UDP and may miss the last TRUTH messages on a loaded machine
  // (seen: the pursuer drawn one tick back, failing under a parallel build): each robot must
  // stand at one of its logged poses of the episode's last quarter second.
  const std::vector<pe::world_state_t>& truth = log.truth();
  ASSERT_FALSE(truth.empty());
  const std::size_t last_ticks = std::min<std::size_t>(truth.size(), 5);
  for (std::size_t i = 0; i < truth.back().robots.size(); ++i) {
    const pe::robot_state_t& robot = truth.back().robots[i];
    const cv::Vec3b colour = Bgr(robot.role == "pursuer" ? view::kPursuerBgr : view::kEvaderBgr);
    bool found = false;
    for (std::size_t k = truth.size() - last_ticks; k < truth.size() && !found; ++k) {
      const pe::robot_state_t& at = truth[k].robots[i];
      const cv::Point2d p = renderer.WorldToPixel(Vec2(at.x, at.y));
      const cv::Point c(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
      found = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx)
          found = found && img.at<cv::Vec3b>(c + cv::Point(dx, dy)) == colour;
      }
    }
    EXPECT_TRUE(found) << robot.robot_id << " is at none of its last " << last_ticks
                       << " logged poses in the live viewer's picture";
  }
}

TEST_F(RecordedEpisode, VideoHoldsOneFramePerStepOfTheEpisode) {
  const std::string avi = rec_->dir + "/episode.avi";
  const RunResult r = pe::test::Run(
      {BinPath("pe_view"), "--log", rec_->log_path, "--video", avi, "--speed", "10", "--fps", "5"},
      120s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  cv::VideoCapture cap(avi);
  ASSERT_TRUE(cap.isOpened());
  // One frame per 2 simulated seconds, from 0 to the end inclusive.
  const double sim_s = rec_->live["sim_time_s"].get<double>();
  const int expected = static_cast<int>(std::ceil(sim_s / 2.0 - 1e-9)) + 1;
  int frames = 0;
  cv::Mat frame;
  while (cap.read(frame)) {
    ++frames;
    EXPECT_EQ(frame.size(), cv::Size(900, 628));  // the arena's 600 px world, panes, status bar
  }
  EXPECT_EQ(frames, expected);
}

}  // namespace
}  // namespace pe::test
