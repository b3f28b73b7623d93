// pe_view: draws an episode (world, robots, trails, vision rays, goal, best paths, behaviours,
// simulated time, and each agent's belief map) from an lcm-logger log (--log FILE) or live LCM
// (--lcm-url URL), to a window (--window), a PNG at a simulated time (--png FILE --at S) or a
// video of the whole episode (--video FILE.avi|.mp4, --speed, --fps). PNG and video need no
// display.

#include <signal.h>
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/pe_log/episode_log.hpp"
#include "tools/pe_log/logged_scenario.hpp"
#include "tools/pe_view/renderer.hpp"
#include "tools/pe_view/video.hpp"

namespace {

std::atomic<bool> g_stop{false};  // SIGINT/SIGTERM: finish the outputs and exit
void OnSignal(int) { g_stop = true; }

using Clock = std::chrono::steady_clock;
const char* const kWindow = "pe_view";

struct Options {
  std::string log_path;
  std::optional<std::string> lcm_url;
  std::string map_override;
  std::string scenario_path;
  bool window = false;
  std::string png_path;
  std::optional<double> at_s;
  std::string video_path;
  double speed = 1.0;
  double fps = 20.0;
  double timeout_s = 0.0;
  pe::view::RenderOptions render;
};

std::int64_t ToUs(double s) { return std::llround(s * 1e6); }

// Everything the renderer needs besides the messages: the scenario, its map, the renderer.
struct Scene {
  std::unique_ptr<pe::logs::LoggedScenario> logged;
  std::unique_ptr<pe::view::Renderer> renderer;
  std::int64_t nonce = 0;
};

std::unique_ptr<Scene> MakeScene(const pe::provenance_t& prov, const Options& opt) {
  auto scene = std::make_unique<Scene>();
  scene->logged = pe::logs::LoadLoggedScenario(prov, opt.map_override);
  if (!scene->logged->map_hash_matches) {
    std::cerr << "pe_view: warning: " << scene->logged->map_hash_note << "\n";
  }
  scene->nonce = prov.nonce;
  scene->renderer = std::make_unique<pe::view::Renderer>(scene->logged->map,
                                                         &scene->logged->scenario, opt.render);
  return scene;
}

// A scene from --scenario, for a live viewer that starts after the episode's PROVENANCE.
std::unique_ptr<Scene> MakeSceneFromFile(const Options& opt) {
  auto scene = std::make_unique<Scene>();
  scene->logged = std::make_unique<pe::logs::LoggedScenario>();
  scene->logged->scenario = pe::LoadScenario(opt.scenario_path);
  if (!opt.map_override.empty()) scene->logged->scenario.map_path = opt.map_override;
  scene->logged->map = pe::LoadMap(scene->logged->scenario.map_path);
  scene->logged->map_hash_matches = true;
  scene->renderer = std::make_unique<pe::view::Renderer>(scene->logged->map,
                                                         &scene->logged->scenario, opt.render);
  return scene;
}

void WritePng(const std::string& path, const cv::Mat& img) {
  if (!cv::imwrite(path, img)) throw pe::InputError("--png " + path + ": cannot write the file");
}

// The end of an episode: its final EPISODE, else the last message.
std::int64_t EndUtime(const pe::logs::EpisodeLog& log) {
  const pe::episode_status_t* e = log.FinalEpisode();
  return e != nullptr ? e->utime : log.LastUtime();
}

int RunOffline(const Options& opt) {
  const pe::logs::EpisodeLog log = pe::logs::ReadEpisodeLog(opt.log_path, true);
  const std::unique_ptr<Scene> scene = MakeScene(*log.provenance(), opt);
  const pe::view::Renderer& r = *scene->renderer;
  const std::int64_t end_us = EndUtime(log);
  if (!opt.png_path.empty()) {
    const std::int64_t t = opt.at_s ? ToUs(*opt.at_s) : end_us;
    WritePng(opt.png_path, r.Render(log, t));
    std::cerr << "pe_view: wrote " << opt.png_path << " at t = " << std::min(t, end_us) * 1e-6
              << " s\n";
  }
  const double step_us = opt.speed / opt.fps * 1e6;
  if (!opt.video_path.empty()) {
    pe::view::VideoOut video(opt.video_path, opt.fps, r.layout().canvas);
    for (std::int64_t k = 0;; ++k) {
      const std::int64_t t = std::llround(static_cast<double>(k) * step_us);
      video.Write(r.Render(log, std::min(t, end_us)));
      if (t >= end_us || g_stop) break;
    }
    std::cerr << "pe_view: wrote " << opt.video_path << ": " << video.frames() << " frames at "
              << opt.fps << " fps, " << opt.speed << "x\n";
  }
  if (opt.window) {
    cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE);
    const auto frame_wall = std::chrono::duration<double>(1.0 / opt.fps);
    const Clock::time_point start = Clock::now();
    for (std::int64_t k = 0; !g_stop; ++k) {
      const std::int64_t t =
          std::min<std::int64_t>(std::llround(static_cast<double>(k) * step_us), end_us);
      cv::imshow(kWindow, r.Render(log, t));
      const auto due = start + std::chrono::duration_cast<Clock::duration>(frame_wall * (k + 1));
      const int wait_ms = std::max<int>(
          1,
          static_cast<int>(
              std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now()).count()));
      const int key = cv::waitKey(t >= end_us ? 0 : wait_ms);  // hold the last frame
      if (key == 'q' || key == 27 || t >= end_us) break;
    }
  }
  return 0;
}

class LiveFeed {
 public:
  explicit LiveFeed(pe::logs::EpisodeLog& log) : log_(log) {}
  void OnMessage(const lcm::ReceiveBuffer* buf, const std::string& channel) {
    log_.Add(channel, buf->data, static_cast<int>(buf->data_size), true);
  }

 private:
  pe::logs::EpisodeLog& log_;
};

int RunLive(const Options& opt) {
  lcm::LCM lcm(*opt.lcm_url);
  if (!lcm.good()) throw pe::InputError("--lcm-url '" + *opt.lcm_url + "': cannot open LCM");
  pe::logs::EpisodeLog log;
  LiveFeed feed(log);
  // One subscription for every channel: LCM's default queue of 30 would drop a lockstep episode's
  // messages while a frame is drawn.
  lcm.subscribe(".*", &LiveFeed::OnMessage, &feed)->setQueueCapacity(100000);

  std::unique_ptr<Scene> scene;
  if (!opt.scenario_path.empty()) scene = MakeSceneFromFile(opt);
  std::unique_ptr<pe::view::VideoOut> video;
  std::int64_t next_video_frame = 0;
  bool png_written = opt.png_path.empty();
  const double step_us = opt.speed / opt.fps * 1e6;
  const auto frame_wall = std::chrono::duration<double>(1.0 / opt.fps);
  const Clock::time_point start = Clock::now();
  Clock::time_point next_show = start;
  std::optional<Clock::time_point> ended;  // when the final EPISODE arrived
  bool truth_warned = false;
  if (opt.window) cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE);

  while (!g_stop) {
    lcm.handleTimeout(10);
    const Clock::time_point now = Clock::now();
    if (opt.timeout_s > 0 && now - start > std::chrono::duration<double>(opt.timeout_s)) break;
    // A new episode (or the first PROVENANCE after --scenario): its logged scenario wins.
    if (log.provenance() && (!scene || scene->nonce != log.provenance()->nonce)) {
      scene = MakeScene(*log.provenance(), opt);
      video.reset();
      next_video_frame = 0;
    }
    if (!scene) continue;
    const pe::view::Renderer& r = *scene->renderer;
    const std::int64_t t_now = log.LastUtime();
    if (!png_written && opt.at_s && t_now >= ToUs(*opt.at_s)) {
      WritePng(opt.png_path, r.Render(log, ToUs(*opt.at_s)));
      png_written = true;
    }
    if (!opt.video_path.empty()) {
      if (!video)
        video = std::make_unique<pe::view::VideoOut>(opt.video_path, opt.fps, r.layout().canvas);
      for (; next_video_frame <= t_now; next_video_frame += std::llround(step_us)) {
        video->Write(r.Render(log, next_video_frame));
      }
    }
    if (opt.window && now >= next_show) {
      cv::imshow(kWindow, r.Render(log, t_now));
      const int key = cv::waitKey(1);
      if (key == 'q' || key == 27) break;
      next_show = now + std::chrono::duration_cast<Clock::duration>(frame_wall);
    }
    // EPISODE comes once a simulated second, TRUTH every tick: EPISODE alone means no monitor.
    if (!truth_warned && !log.episodes().empty() && log.truth().empty()) {
      std::cerr << "pe_view: EPISODE heard but no TRUTH: start pe_sim and the agents with "
                   "--monitor (pe_run --monitor)\n";
      truth_warned = true;
    }
    if (log.FinalEpisode() != nullptr && !ended) ended = now;
    // After the end, a moment for the last messages, then finish (a window stays until closed).
    if (ended && now - *ended > std::chrono::milliseconds(500) && !opt.window) break;
  }
  if (scene) {
    const pe::view::Renderer& r = *scene->renderer;
    if (!png_written) {
      const std::int64_t t = opt.at_s ? ToUs(*opt.at_s) : EndUtime(log);
      WritePng(opt.png_path, r.Render(log, t));
    }
    if (video) {
      std::cerr << "pe_view: wrote " << opt.video_path << ": " << video->frames() << " frames\n";
    }
  } else if (!opt.png_path.empty() || !opt.video_path.empty()) {
    std::cerr << "pe_view: no PROVENANCE heard on '" << *opt.lcm_url
              << "' (start pe_view before the episode, or pass --scenario): nothing written\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pe_view: draw a pursuit-evasion episode from a log or live LCM"};
  Options opt;
  std::string lcm_url;
  auto* log_opt = app.add_option("--log", opt.log_path, "lcm-logger log file (pe_run --log)");
  auto* url_opt = app.add_option("--lcm-url", lcm_url, "live: LCM URL to listen on");
  log_opt->excludes(url_opt);
  app.add_option("--map", opt.map_override, "map YAML instead of the logged map path");
  app.add_option("--scenario", opt.scenario_path,
                 "live: scenario file, to draw before the episode's PROVENANCE is heard");
  app.add_flag("--window", opt.window, "show a window (needs a display)");
  app.add_option("--png", opt.png_path, "write a PNG of one moment");
  app.add_option("--at", opt.at_s, "simulated time of the PNG [s] (default: the episode's end)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--video", opt.video_path,
                 "write a video of the episode (.avi: MJPG, .mp4: mp4v)");
  app.add_option("--speed", opt.speed, "simulated seconds per video second")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  app.add_option("--fps", opt.fps, "video and window frames per second")
      ->check(CLI::Range(1.0, 120.0))
      ->capture_default_str();
  app.add_option("--scale", opt.render.scale, "world pixels per map pixel")
      ->check(CLI::Range(0.1, 8.0))
      ->capture_default_str();
  app.add_option("--timeout-s", opt.timeout_s, "live: stop after this much wall time (0: never)")
      ->check(CLI::Range(0.0, 1e6));
  bool no_rays = false, no_trails = false, no_paths = false;
  app.add_flag("--no-rays", no_rays, "do not draw the vision rays");
  app.add_flag("--no-trails", no_trails, "do not draw the trails");
  app.add_flag("--no-paths", no_paths, "do not draw best paths, goals and predictions");
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;
  opt.render.rays = !no_rays;
  opt.render.trails = !no_trails;
  opt.render.paths = !no_paths;
  if (*url_opt || opt.log_path.empty()) opt.lcm_url = lcm_url;
  if (!opt.window && opt.png_path.empty() && opt.video_path.empty()) {
    std::cerr << "pe_view: choose an output: --window, --png FILE or --video FILE\n";
    return pe::kExitBadInput;
  }
  const auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && *v != '\0';
  };
  if (opt.window && !set("DISPLAY") && !set("WAYLAND_DISPLAY")) {
    // Checked here: without a display, OpenCV's Qt back end aborts the process.
    std::cerr << "pe_view: --window needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is "
                 "set; write a picture (--png FILE --at S) or a video (--video FILE) instead\n";
    return pe::kExitBadInput;
  }
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
  try {
    return opt.lcm_url ? RunLive(opt) : RunOffline(opt);
  } catch (const pe::InputError& e) {
    std::cerr << "pe_view: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_view: " << e.what() << "\n";
    return 1;
  }
}
