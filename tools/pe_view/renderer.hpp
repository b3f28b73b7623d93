#pragma once
// Draws one moment of an episode, as the paper's Fig. 4: the world (map picture, goal, vision rays,
// trails, each agent's best path and prediction, both robots as triangles in their colours, each
// agent's behaviour) and beside it each agent's own belief map ("Pursuer view", "Evader view").
//
// Layout at scale s on a W x H pixel map: a status bar of kBarPx rows on top (simulated time,
// behaviours, outcome); below it the world pane, W*s x H*s, at x = 0; to its right the two belief
// panes, (W*s/2) x (H*s/2) each, the pursuer's on top. Colours (BGR): pursuer blue (255, 0, 0),
// evader red (0, 0, 255); belief cells unknown grey (128), free white, occupied black.
//
// The planner's population is not drawn: no message carries it (telemetry has the best path only).

#include <opencv2/core.hpp>
#include <string>

#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tools/pe_log/episode_log.hpp"

namespace pe::view {

struct RenderOptions {
  double scale = 1.0;  // world pixels per map pixel
  bool rays = true;    // vision rays of the last sensor frame (SENSORS_<ID>)
  bool trails = true;
  bool paths = true;  // best path, goal and prediction from telemetry
};

inline const cv::Scalar kPursuerBgr(255, 0, 0);
inline const cv::Scalar kEvaderBgr(0, 0, 255);
inline constexpr int kBarPx = 28;
inline constexpr std::uint8_t kUnknownGrey = 128;

struct Layout {
  double scale = 1.0;
  cv::Rect world;
  cv::Rect pursuer_pane;
  cv::Rect evader_pane;
  cv::Size canvas;
};

class Renderer {
 public:
  // `scenario` may be null (live, before PROVENANCE): then no goal circle is drawn.
  Renderer(const MapData& map, const Scenario* scenario, const RenderOptions& options);

  const Layout& layout() const { return layout_; }
  // Canvas position of a world point in the world pane, or in a belief pane: sub-pixel, pixel i
  // spans [i, i + 1), so the pixel that holds the point is the floor of each coordinate.
  cv::Point2d WorldToPixel(const Vec2& p) const { return ToPane(p, layout_.world); }
  cv::Point2d ToPane(const Vec2& p, const cv::Rect& pane) const;

  // The episode as it was at simulated time t_us (everything logged with utime <= t_us).
  cv::Mat Render(const logs::EpisodeLog& log, std::int64_t t_us) const;

 private:
  void DrawWorld(const logs::EpisodeLog& log, std::int64_t t_us, cv::Mat& canvas) const;
  void DrawBelief(const logs::EpisodeLog& log, const std::string& robot_id, bool pursuer,
                  std::int64_t t_us, const cv::Rect& pane, cv::Mat& canvas) const;

  const MapData& map_;
  const Scenario* scenario_;
  const RenderOptions options_;
  Layout layout_;
  cv::Mat world_bg_;  // the map picture at the world pane's size
};

// A caption for the status bar: "t = 12.35 s   P1 pursuer: explore   E1 evader: go_to_goal".
std::string StatusText(const logs::EpisodeLog& log, std::int64_t t_us);

}  // namespace pe::view
